# The Python module liftdyn: the compiled extension liftdyn._liftdyn (pybind11, python/src) and the
# pure-Python package (python/liftdyn). Both are assembled in ${PROJECT_BINARY_DIR}/python/liftdyn, so
# PYTHONPATH=<build>/python imports the CMake-built module; `pip install .` (scikit-build-core) installs
# the same files, component `python`, into the wheel.
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(LIFTDYN_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/liftdyn)
file(GLOB LIFTDYN_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(liftdyn_python ${LIFTDYN_BINDING_SOURCES})
target_link_libraries(liftdyn_python PRIVATE liftdyn::liftdyn liftdyn_warnings)
# Every binding file starts from bindings.hpp (pybind11 and the engine's umbrella header: about half of a
# binding file's compile time): it is compiled once, as the module's precompiled header.
target_precompile_headers(liftdyn_python PRIVATE src/bindings.hpp)
set_target_properties(liftdyn_python PROPERTIES OUTPUT_NAME _liftdyn
  LIBRARY_OUTPUT_DIRECTORY ${LIFTDYN_PYTHON_PACKAGE_DIR})

file(GLOB LIFTDYN_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/liftdyn
  ${CMAKE_CURRENT_SOURCE_DIR}/liftdyn/*.py ${CMAKE_CURRENT_SOURCE_DIR}/liftdyn/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/liftdyn/py.typed)
foreach(file ${LIFTDYN_PYTHON_FILES})
  configure_file(liftdyn/${file} ${LIFTDYN_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
  install(FILES liftdyn/${file} DESTINATION liftdyn COMPONENT python EXCLUDE_FROM_ALL)
endforeach()
install(TARGETS liftdyn_python LIBRARY DESTINATION liftdyn COMPONENT python EXCLUDE_FROM_ALL)

if(LIFTDYN_BUILD_TESTS)
  # The pytest suite (tests/python) against the module in the build tree and the CLI beside it.
  # mypy's stubtest (about 12 s of CPU) is a test of its own, so that ctest -j runs it beside the suite.
  set(LIFTDYN_STUBTEST ${PROJECT_SOURCE_DIR}/tests/python/test_stubtest.py)
  add_test(NAME python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --ignore=${LIFTDYN_STUBTEST}
            ${PROJECT_SOURCE_DIR}/tests/python)
  add_test(NAME python.stubtest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${LIFTDYN_STUBTEST})
  set_tests_properties(python.pytest python.stubtest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LIFTDYN_CLI=$<TARGET_FILE:liftdyn_cli>;LIFTDYN_DATA_DIR=${PROJECT_SOURCE_DIR}/data;LIFTDYN_EXAMPLE_OUTPUT=${PROJECT_BINARY_DIR}/examples")
  # scripts/figures.sh draws every picture of docs/figures with the module's plot() methods (matplotlib:
  # Debian's python3-matplotlib, scripts/install-deps.sh), into the build tree.
  add_test(NAME docs.figures_script_draws_every_figure
    COMMAND bash -c "rm -rf ${PROJECT_BINARY_DIR}/tests/figures && PYTHON=${Python_EXECUTABLE} bash ${PROJECT_SOURCE_DIR}/scripts/figures.sh --out ${PROJECT_BINARY_DIR}/tests/figures $<TARGET_FILE:liftdyn_cli> && test $(ls ${PROJECT_BINARY_DIR}/tests/figures/*.png | wc -l) -eq $(ls ${PROJECT_SOURCE_DIR}/docs/figures/*.png | wc -l)")
  set_tests_properties(docs.figures_script_draws_every_figure PROPERTIES TIMEOUT 600)
endif()
