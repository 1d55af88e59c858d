cmake_policy(SET CMP0007 NEW)
# The layout rules of docs/design.md, checked on a source tree:
#
# 1. The layer order. Every #include (quoted or in <>) of include/liftdyn/, src/, apps/ and python/src/
#    names a layer at or below its own:
#      base      constants.hpp, enum_names.hpp, field_table.hpp,        includes base only
#                version.hpp
#      internal  src/internal/ (private helpers)                        includes base
#      numerics  general numerics, no physics                           includes base, internal
#      shiplift  paper 1          } siblings: neither includes          include base, internal, numerics
#      crane     paper 2          } the other
#      io        files                                                  includes the above
#      report    the reproduction report, the batch check              includes the above
#      apps      apps/ and python/src/ (the program, the bindings)      includes everything
#    and a layer includes itself. A layer is named by its folder: liftdyn/<layer>/x.hpp, its umbrella
#    liftdyn/<layer>.hpp, or a private header <layer>/x.hpp of src/<layer>/; liftdyn/liftdyn.hpp (every
#    layer) is for apps only. Other includes (the standard library, Eigen, a header beside the file) are
#    not layers and are allowed.
# 2. No C++ file is over 400 lines.
# 3. Every public header include/liftdyn/<path>.hpp has its test file tests/<path>_test.cpp.
#
# Usage: cmake -DSOURCE_DIR=<repo> -P check_layout.cmake. tests/layout/check_layout_test.cmake checks
# that each rule refuses a tree that breaks it.

set(layers base internal numerics shiplift crane io report apps)
set(allowed_base base)
set(allowed_internal base internal)
set(allowed_numerics base internal numerics)
set(allowed_shiplift base internal numerics shiplift)
set(allowed_crane base internal numerics crane)
set(allowed_io base internal numerics shiplift crane io)
set(allowed_report base internal numerics shiplift crane io report)
set(allowed_apps base internal numerics shiplift crane io report apps all)
# liftdyn.hpp itself: the umbrella of every library layer.
set(allowed_all base internal numerics shiplift crane io report)
set(library_layers internal numerics shiplift crane io report)

# The layer of the file `rel` (relative to SOURCE_DIR) into `out`; empty when it is in none.
function(layer_of_file rel out)
  set(layer "")
  if(rel MATCHES "^include/liftdyn/(constants|enum_names|field_table|version)\\.hpp$")
    set(layer base)
  elseif(rel STREQUAL "include/liftdyn/liftdyn.hpp")
    set(layer all)
  elseif(rel MATCHES "^include/liftdyn/([a-z_]+)(/|\\.hpp$)")
    set(layer ${CMAKE_MATCH_1})
  elseif(rel MATCHES "^src/([a-z_]+)/")
    set(layer ${CMAKE_MATCH_1})
  elseif(rel MATCHES "^(apps|python/src)/")
    set(layer apps)
  endif()
  set(${out} "${layer}" PARENT_SCOPE)
endfunction()

# The layer named by the include path `path` into `out`; empty when it names none.
function(layer_of_include path out)
  set(layer "")
  if(path MATCHES "^liftdyn/(constants|enum_names|field_table|version)\\.hpp$")
    set(layer base)
  elseif(path STREQUAL "liftdyn/liftdyn.hpp")
    set(layer all)
  elseif(path MATCHES "^liftdyn/([a-z_]+)(/|\\.hpp$)")
    set(layer ${CMAKE_MATCH_1})
  elseif(path MATCHES "^([a-z_]+)/")
    list(FIND library_layers "${CMAKE_MATCH_1}" known)
    if(known GREATER -1)
      set(layer ${CMAKE_MATCH_1})
    endif()
  endif()
  set(${out} "${layer}" PARENT_SCOPE)
endfunction()

set(violations "")
file(GLOB_RECURSE layered RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/include/liftdyn/* ${SOURCE_DIR}/src/*.[ch]pp
     ${SOURCE_DIR}/apps/*.[ch]pp ${SOURCE_DIR}/python/src/*.[ch]pp)
foreach(rel ${layered})
  layer_of_file("${rel}" from)
  if(from STREQUAL "")
    continue()
  endif()
  if(NOT DEFINED allowed_${from})
    set(violations "${violations}\n  ${rel}: in no layer of the order (${layers})")
    continue()
  endif()
  file(STRINGS ${SOURCE_DIR}/${rel} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${lines})
    if(NOT line MATCHES "#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
      continue()
    endif()
    layer_of_include("${CMAKE_MATCH_1}" to)
    if(to STREQUAL "")
      continue()
    endif()
    list(FIND allowed_${from} "${to}" ok)
    if(ok EQUAL -1)
      string(REPLACE "all" "every layer (liftdyn.hpp)" to_text "${to}")
      set(violations "${violations}\n  ${rel}: ${from} includes ${to_text}: ${line}")
    endif()
  endforeach()
endforeach()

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
list(LENGTH layered layered_count)
message(STATUS "layout rule holds on ${count} C++ files (layer order checked on ${layered_count})")
