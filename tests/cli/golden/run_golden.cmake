# Runs one golden case: CLI with ARGS (a ;-list) must exit 0 and print what the file EXPECTED holds:
# the same text, and every number within the tolerance of its column (tolerances.txt, compared by
# compare_golden.py with PYTHON). Without PYTHON the output must be byte for byte the file.
# Usage: cmake -DCLI=... -DARGS=... -DEXPECTED=... [-DPYTHON=...] -P run_golden.cmake
execute_process(COMMAND ${CLI} ${ARGS} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}, stderr: ${err}")
endif()
get_filename_component(name ${EXPECTED} NAME)
set(actual ${CMAKE_CURRENT_BINARY_DIR}/${name}.actual)
file(WRITE ${actual} "${out}")
set(hint "actual output written to ${actual} (diff them; if the change is intended, run "
         "tests/cli/golden/update_golden.sh and say why in the commit)")
if(PYTHON)
  get_filename_component(here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
  execute_process(COMMAND ${PYTHON} ${here}/compare_golden.py ${EXPECTED} ${actual}
                  OUTPUT_VARIABLE report ERROR_VARIABLE report_err RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "${report}${report_err}" ${hint})
  endif()
else()
  file(READ ${EXPECTED} expected)
  if(NOT out STREQUAL expected)
    message(FATAL_ERROR "stdout differs from ${EXPECTED}; " ${hint})
  endif()
endif()
file(REMOVE ${actual})
