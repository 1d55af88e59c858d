# Runs one golden case: CLI with ARGS (a ;-list) must exit 0 and print exactly the file EXPECTED.
# Usage: cmake -DCLI=... -DARGS=... -DEXPECTED=... -P run_golden.cmake
execute_process(COMMAND ${CLI} ${ARGS} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}, stderr: ${err}")
endif()
file(READ ${EXPECTED} expected)
if(NOT out STREQUAL expected)
  get_filename_component(name ${EXPECTED} NAME)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.actual "${out}")
  message(FATAL_ERROR "stdout differs from ${EXPECTED}; actual output written to "
                      "${CMAKE_CURRENT_BINARY_DIR}/${name}.actual (diff them; if the change is intended, "
                      "run tests/cli/golden/update_golden.sh and say why in the commit)")
endif()
