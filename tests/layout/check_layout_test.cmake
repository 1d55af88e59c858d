cmake_policy(SET CMP0007 NEW)
# The checker check_layout.cmake refuses every tree that breaks a rule and accepts one that keeps them.
# It runs on scratch trees under WORK_DIR: a clean tree with one file per layer, each including every
# layer it may, then for each forbidden (layer, included layer) pair the same tree with that include
# added, and one tree per other rule (a file of 401 lines, a header without its test file, a folder
# that is no layer). The order is stated here independently of the checker's tables, as ranks:
#   base < internal < numerics < shiplift = crane (siblings) < io < report < apps;
# a layer may include a layer of lower rank, or itself.
# Usage: cmake -DCHECKER=<check_layout.cmake> -DWORK_DIR=<scratch dir> -P check_layout_test.cmake

set(ranks base:0 internal:1 numerics:2 shiplift:3 crane:3 io:4 report:5 apps:6)
# A file of each layer in the scratch tree, and how another file includes it (apps is never included).
set(file_base include/liftdyn/constants.hpp)
set(file_internal src/internal/checks.hpp)
set(file_numerics include/liftdyn/numerics/grid.hpp)
set(file_shiplift include/liftdyn/shiplift/model.hpp)
set(file_crane include/liftdyn/crane/pendulum.hpp)
set(file_io include/liftdyn/io/lift_data.hpp)
set(file_report include/liftdyn/report/batch.hpp)
set(file_apps apps/liftdyn/main.cpp)
set(include_base "liftdyn/constants.hpp")
set(include_internal "internal/checks.hpp")
set(include_numerics "liftdyn/numerics/grid.hpp")
set(include_shiplift "liftdyn/shiplift/model.hpp")
set(include_crane "liftdyn/crane/pendulum.hpp")
set(include_io "liftdyn/io/lift_data.hpp")
set(include_report "liftdyn/report/batch.hpp")
set(layers base internal numerics shiplift crane io report apps)
set(included base internal numerics shiplift crane io report)

function(rank_of layer out)
  foreach(entry ${ranks})
    string(REPLACE ":" ";" pair ${entry})
    list(GET pair 0 name)
    if(name STREQUAL layer)
      list(GET pair 1 rank)
      set(${out} ${rank} PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

function(may_include from to out)
  rank_of(${from} rf)
  rank_of(${to} rt)
  if(from STREQUAL to OR rt LESS rf)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# The clean tree: every layer's file includes every layer it may, plus each public header's test file.
set(clean ${WORK_DIR}/template)
file(REMOVE_RECURSE ${WORK_DIR})
foreach(from ${layers})
  set(text "#pragma once\n#include <vector>\n")
  foreach(to ${included})
    may_include(${from} ${to} ok)
    if(ok AND NOT from STREQUAL to)
      set(text "${text}#include \"${include_${to}}\"\n")
    endif()
  endforeach()
  file(WRITE ${clean}/${file_${from}} "${text}")
  if(file_${from} MATCHES "^include/liftdyn/(.*)\\.hpp$")
    file(WRITE ${clean}/tests/${CMAKE_MATCH_1}_test.cpp "#include \"${include_${from}}\"\n")
  endif()
endforeach()
# The program may include the umbrella of every layer; a binding is at the program's level.
file(WRITE ${clean}/include/liftdyn/liftdyn.hpp "#pragma once\n#include \"liftdyn/report.hpp\"\n")
file(WRITE ${clean}/include/liftdyn/report.hpp "#pragma once\n#include \"liftdyn/report/batch.hpp\"\n")
file(APPEND ${clean}/${file_apps} "#include \"liftdyn/liftdyn.hpp\"\n#include \"options.hpp\"\n")
file(WRITE ${clean}/python/src/module.cpp "#include <liftdyn/liftdyn.hpp>\n#include \"internal/checks.hpp\"\n")

set(failures "")
set(cases 0)
# Runs the checker on the clean tree after `edit_cmd` (a list: APPEND|WRITE, path, text); expects
# acceptance when `expect` is "pass", else a refusal whose message contains `expect`.
function(run_case name expect)
  set(tree ${WORK_DIR}/${name})
  file(COPY ${clean}/ DESTINATION ${tree})
  if(ARGC GREATER 2)
    file(${ARGV2} ${tree}/${ARGV3} "${ARGV4}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${tree} -P ${CHECKER}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \t\r\n]+" " " said "${out}${err}")
  if(expect STREQUAL "pass")
    if(NOT rc EQUAL 0)
      set(failures "${failures}\n  ${name}: refused a clean tree: ${said}" PARENT_SCOPE)
    endif()
  elseif(rc EQUAL 0)
    set(failures "${failures}\n  ${name}: accepted, expected a refusal naming '${expect}'" PARENT_SCOPE)
  else()
    string(FIND "${said}" "${expect}" at)
    if(at EQUAL -1)
      set(failures "${failures}\n  ${name}: refused without naming '${expect}': ${said}" PARENT_SCOPE)
    endif()
  endif()
  math(EXPR n "${cases} + 1")
  set(cases ${n} PARENT_SCOPE)
  file(REMOVE_RECURSE ${tree})
endfunction()

run_case(clean pass)
# Every forbidden pair, by the ranks above.
foreach(from ${layers})
  foreach(to ${included})
    may_include(${from} ${to} ok)
    if(NOT ok)
      run_case(${from}_includes_${to} "${file_${from}}: ${from} includes ${to}"
               APPEND ${file_${from}} "#include \"${include_${to}}\"\n")
    endif()
  endforeach()
endforeach()
# The other spellings of an include: <...>, an umbrella header, a private header of src/<layer>/, the
# umbrella of every layer; and a source file of src/<layer>/.
run_case(angle_brackets "numerics includes io" APPEND ${file_numerics} "#include <liftdyn/io/lift_data.hpp>\n")
run_case(umbrella "crane includes shiplift" APPEND ${file_crane} "#  include \"liftdyn/shiplift.hpp\"\n")
run_case(private_header "src/internal/checks.hpp: internal includes shiplift"
         APPEND ${file_internal} "#include \"shiplift/lti_run_start.hpp\"\n")
run_case(every_layer "report includes every layer" APPEND ${file_report} "#include \"liftdyn/liftdyn.hpp\"\n")
run_case(source_file "src/numerics/grid.cpp: numerics includes crane"
         WRITE src/numerics/grid.cpp "#include \"liftdyn/numerics/grid.hpp\"\n#include \"liftdyn/crane/pendulum.hpp\"\n")
run_case(unknown_folder "include/liftdyn/plots/figure.hpp: in no layer"
         WRITE include/liftdyn/plots/figure.hpp "#pragma once\n")
# The 400-line limit and the test file of every header.
string(REPEAT "int x;\n" 401 long_text)
run_case(long_file "src/numerics/long.cpp: 401 lines" WRITE src/numerics/long.cpp "${long_text}")
string(REPEAT "int x;\n" 400 limit_text)
run_case(file_at_limit pass WRITE src/numerics/limit.cpp "${limit_text}")
run_case(untested_header "include/liftdyn/crane/winch.hpp: no tests/crane/winch_test.cpp"
         WRITE include/liftdyn/crane/winch.hpp "#pragma once\n")

if(failures)
  message(FATAL_ERROR "the layout checker is wrong on ${cases} scratch trees:${failures}")
endif()
message(STATUS "the layout checker refuses each broken tree and accepts the clean ones (${cases} trees)")
