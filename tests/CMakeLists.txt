find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per <concept>_test.cpp (one per header). The data directory and the path of the
# command-line program are passed as compile definitions so tests read the bundled files and run the CLI.
function(liftdyn_add_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE liftdyn::liftdyn GTest::gtest GTest::gtest_main liftdyn_warnings)
  target_compile_definitions(${name} PRIVATE
    LIFTDYN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    LIFTDYN_CLI="$<TARGET_FILE:liftdyn_cli>")
  if(LIFTDYN_SANITIZE)
    target_compile_definitions(${name} PRIVATE LIFTDYN_SANITIZE_BUILD)
  endif()
  add_dependencies(${name} liftdyn_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB_RECURSE LIFTDYN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# GoogleTest's header costs each test file about 1.7 s of CPU to parse: it is compiled once, as a
# precompiled header of the first test program, and every other test program (all are compiled with the
# same flags and definitions) reuses it. scripts/build.sh sets the ccache sloppiness this needs.
set(pch_owner "")
foreach(source ${LIFTDYN_TEST_SOURCES})
  liftdyn_add_test(${source})
  get_filename_component(name ${source} NAME_WE)
  if(pch_owner)
    target_precompile_headers(${name} REUSE_FROM ${pch_owner})
  else()
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h>)
    set(pch_owner ${name})
  endif()
endforeach()

# The installed CMake package works for a consumer project (install + find_package + link + run).
# Not in sanitizer builds: the consumer is not linked with the sanitizer runtime.
if(NOT LIFTDYN_SANITIZE)
# The static case installs this build tree; the shared one builds the library alone again with
# -DBUILD_SHARED_LIBS=ON (a few minutes on two cores without ccache) and runs the same consumers against it.
foreach(kind static shared)
  string(COMPARE EQUAL ${kind} shared shared)
  add_test(NAME packaging.find_package_consumer_${kind}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSHARED=${shared}
            "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging_${kind}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_packaging_test.cmake)
  set_tests_properties(packaging.find_package_consumer_${kind} PROPERTIES TIMEOUT 1200)
endforeach()
endif()

# The bundled lifts file is exactly what its derivation script writes (data/README.md provenance).
find_program(LIFTDYN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LIFTDYN_PYTHON3)
  add_test(NAME data.derivation_reproduces_ship_lifts_csv
    COMMAND bash -c "${LIFTDYN_PYTHON3} ${PROJECT_SOURCE_DIR}/data/derive_ship_lifts.py | diff - ${PROJECT_SOURCE_DIR}/data/ship_lifts.csv")
endif()

# The bundled synthetic accelerogram is exactly what its generator writes (data/README.md).
add_executable(make_synthetic_accelerogram ${PROJECT_SOURCE_DIR}/data/make_synthetic_accelerogram.cpp)
target_link_libraries(make_synthetic_accelerogram PRIVATE liftdyn::liftdyn fmt::fmt liftdyn_warnings)
add_test(NAME data.synthetic_accelerogram_reproduces
  COMMAND bash -c "$<TARGET_FILE:make_synthetic_accelerogram> | diff - ${PROJECT_SOURCE_DIR}/data/synthetic_accelerogram.csv")

# The hostile-input suite (tests/hostile/, docs/reliability.md): one ctest per group of cases.
if(LIFTDYN_PYTHON3)
  set(hostile_flags "")
  if(LIFTDYN_SANITIZE)
    set(hostile_flags --sanitized)
  endif()
  foreach(group structure column name flag io reproducer spec profile seed threads output compare message)
    add_test(NAME hostile.${group}
      COMMAND ${LIFTDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_cases.py $<TARGET_FILE:liftdyn_cli>
              --group ${group} --timeout 20 ${hostile_flags})
    set_tests_properties(hostile.${group} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# `lifts check` on 1e5 rows stays below 5.6 kB of peak memory per row in every format (Release only: the
# sanitizers' shadow memory is no measure of the program's).
if(LIFTDYN_PYTHON3 AND NOT LIFTDYN_SANITIZE)
  add_test(NAME cli.lifts_check_memory_per_row
    COMMAND ${LIFTDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/lifts_check_memory.py $<TARGET_FILE:liftdyn_cli>
            ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(cli.lifts_check_memory_per_row PROPERTIES TIMEOUT 300)
endif()

# Golden CLI outputs: every case of tests/cli/golden/commands.txt prints its committed file, the text
# exactly and each number within the tolerance of its column (tests/cli/golden/tolerances.txt).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden/commands.txt golden_lines REGEX "^[^#].*\\|")
foreach(line ${golden_lines})
  string(REGEX REPLACE "^ *([^ |]+) *\\|.*$" "\\1" golden_name "${line}")
  string(REGEX REPLACE "^[^|]*\\| *(.*[^ ]) *$" "\\1" golden_args "${line}")
  separate_arguments(golden_args UNIX_COMMAND "${golden_args}")
  add_test(NAME golden.${golden_name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:liftdyn_cli> "-DARGS=${golden_args}"
            -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/cli/golden/expected/${golden_name}.out
            -DPYTHON=${LIFTDYN_PYTHON3} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden/run_golden.cmake)
endforeach()
# The comparison itself: rounding passes, a change of 1e-6 in any committed golden file fails.
if(LIFTDYN_PYTHON3)
  add_test(NAME golden.comparison_accepts_rounding_only
    COMMAND ${LIFTDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden/compare_golden_test.py)
endif()

# The layer order (internal < numerics < shiplift, crane < io < report < apps), the 400-line limit and a
# test file per public header (docs/design.md).
add_test(NAME layout.include_rule_and_file_size
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.cmake)
# The checker itself refuses a tree that breaks each rule (every forbidden pair of layers) and accepts one
# that keeps them.
add_test(NAME layout.checker_refuses_each_violation
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.cmake
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layout_scratch -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout_test.cmake)

# The generated documents are current: docs/reproduction.md is exactly what `liftdyn report` writes, and
# the data behind every figure (docs/figures/data) is what scripts/figures.sh writes with this build,
# compared by scripts/compare_figure_data.py at its stated precision. scripts/figures.sh also draws every
# picture with the Python module's plot() methods (the test docs.figures_script_draws_every_figure of
# python/CMakeLists.txt, which knows the module's interpreter).
add_test(NAME docs.reproduction_report_is_current
  COMMAND bash -c "$<TARGET_FILE:liftdyn_cli> report | diff -u ${PROJECT_SOURCE_DIR}/docs/reproduction.md -")
set_tests_properties(docs.reproduction_report_is_current PROPERTIES TIMEOUT 300)
if(LIFTDYN_PYTHON3)
  add_test(NAME docs.figure_data_is_current
    COMMAND bash -c "rm -rf ${CMAKE_CURRENT_BINARY_DIR}/figure_data && bash ${PROJECT_SOURCE_DIR}/scripts/figures.sh --data-only --out ${CMAKE_CURRENT_BINARY_DIR}/figure_data $<TARGET_FILE:liftdyn_cli> && ${LIFTDYN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/compare_figure_data.py ${PROJECT_SOURCE_DIR}/docs/figures/data ${CMAKE_CURRENT_BINARY_DIR}/figure_data/data")
  set_tests_properties(docs.figure_data_is_current PROPERTIES TIMEOUT 300)
endif()

# Every code block of README.md and docs/*.md that claims to run does (tests/docs/run_snippets.py says
# which blocks claim it); the Python blocks need the module, so they are skipped in a build without it.
if(LIFTDYN_PYTHON3)
  set(snippet_flags "")
  if(NOT LIFTDYN_PYTHON)
    set(snippet_flags --no-python)
  endif()
  add_test(NAME docs.snippets_run
    COMMAND ${LIFTDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_snippets.py ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR} $<TARGET_FILE:liftdyn_cli> ${snippet_flags})
  set_tests_properties(docs.snippets_run PROPERTIES TIMEOUT 600)
endif()

# Byte-identical outputs under mpirun for 1, 2 and 4 ranks (the program is built with MPI where CMake
# finds it). Leak checking is off there: Open MPI keeps its own allocations until exit.
if(LIFTDYN_HAVE_MPI AND LIFTDYN_MPIEXEC)
  add_test(NAME cli.mpi_identical_outputs
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:liftdyn_cli> -DMPIEXEC=${LIFTDYN_MPIEXEC}
            -DSPEC=${PROJECT_SOURCE_DIR}/data/uncertainty_example.csv
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_identical_outputs.cmake)
  set_tests_properties(cli.mpi_identical_outputs PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
