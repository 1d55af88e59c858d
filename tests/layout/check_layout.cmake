cmake_policy(SET CMP0007 NEW)
# The layering rule of docs/design.md, checked on the source tree:
#   numerics/ (headers and sources) includes nothing of shiplift/, crane/, io/ or the umbrella headers
#   that pull them in; crane/ includes nothing of shiplift/ or io/; no C++ file is over 400 lines.
#   and every public header has its test file tests/<path>_test.cpp.
# Usage: cmake -DSOURCE_DIR=<repo> -P check_layout.cmake
set(violations "")
function(check_includes layer forbidden_regex)
  file(GLOB_RECURSE files ${SOURCE_DIR}/include/liftdyn/${layer}/* ${SOURCE_DIR}/src/${layer}/*)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${lines})
      if(line MATCHES "${forbidden_regex}")
        file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
        set(violations "${violations}\n  ${rel}: ${line}" PARENT_SCOPE)
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()
check_includes(numerics "liftdyn/(shiplift|crane|io)[/.]|liftdyn/liftdyn\\.hpp")
check_includes(crane "liftdyn/(shiplift|io)[/.]|liftdyn/liftdyn\\.hpp")

file(GLOB_RECURSE cxx ${SOURCE_DIR}/include/*.hpp ${SOURCE_DIR}/src/*.[ch]pp ${SOURCE_DIR}/apps/*.[ch]pp
     ${SOURCE_DIR}/tests/*.[ch]pp ${SOURCE_DIR}/bench/*.cpp ${SOURCE_DIR}/python/*.cpp)
foreach(f ${cxx})
  file(STRINGS ${f} lines)
  list(LENGTH lines n)
  if(n GREATER 400)
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
    set(violations "${violations}\n  ${rel}: ${n} lines (more than 400)")
  endif()
endforeach()

# One test file per header: include/liftdyn/<path>.hpp has tests/<path>_test.cpp. Umbrella headers are
# tested together by tests/umbrella_test.cpp; an -inl.hpp is tested through its declaring header.
set(umbrellas liftdyn numerics shiplift crane io report)
file(GLOB_RECURSE headers RELATIVE ${SOURCE_DIR}/include/liftdyn ${SOURCE_DIR}/include/liftdyn/*.hpp)
foreach(h ${headers})
  string(REGEX REPLACE "\\.hpp$" "" base "${h}")
  list(FIND umbrellas "${base}" umbrella)
  if(umbrella GREATER -1 OR base MATCHES "-inl$")
    continue()
  endif()
  if(NOT EXISTS ${SOURCE_DIR}/tests/${base}_test.cpp)
    set(violations "${violations}\n  include/liftdyn/${h}: no tests/${base}_test.cpp")
  endif()
endforeach()

if(violations)
  message(FATAL_ERROR "layout rule broken:${violations}")
endif()
list(LENGTH cxx count)
message(STATUS "layout rule holds on ${count} C++ files")
