cmake_minimum_required(VERSION 3.16)
project(liftdyn VERSION 0.1.0 DESCRIPTION "Dynamic stability of ship lifts and anti-sway planning of crane trolleys" LANGUAGES CXX)

option(LIFTDYN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LIFTDYN_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" OFF)
option(LIFTDYN_PYTHON "Build the Python module liftdyn (pybind11) under python/" OFF)
option(LIFTDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIFTDYN_FUZZ "Build the libFuzzer harnesses of tests/fuzz/ (clang only; implies the sanitizers)" OFF)
option(LIFTDYN_UNITY_BUILD "Compile the command-line program's command files in unity batches" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_EXTENSIONS OFF)

include(GNUInstallDirs)
# -DBUILD_SHARED_LIBS=ON builds libliftdyn.so; installed programs then find it next to them.
if(BUILD_SHARED_LIBS)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings are errors for the project's own targets only (never exported to consumers).
add_library(liftdyn_warnings INTERFACE)
target_compile_options(liftdyn_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
# Sanitizer reports are fatal (-fno-sanitize-recover), so a test or fuzz run fails on any report.
if(LIFTDYN_SANITIZE OR LIFTDYN_FUZZ)
  target_compile_options(liftdyn_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(liftdyn_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(LIFTDYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LIFTDYN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  target_compile_options(liftdyn_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src)
add_subdirectory(apps/liftdyn)

if(LIFTDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIFTDYN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(LIFTDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(LIFTDYN_PYTHON)
  add_subdirectory(python)
endif()

# ---- install, CMake package and pkg-config file -------------------------------------------------
install(DIRECTORY include/liftdyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development)
install(FILES data/ship_lifts.csv data/lift_template.csv data/uncertainty_example.csv data/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/liftdyn COMPONENT Runtime)
install(EXPORT liftdynTargets NAMESPACE liftdyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/liftdyn
        COMPONENT Development)
# What a consumer's find_package(liftdyn) must find: Eigen for the public headers and, for a static
# library only, the libraries it links privately (a shared library carries them itself). A static
# consumer therefore needs the SUNDIALS, NLopt and fmt development packages as well (README.md).
set(LIFTDYN_PRIVATE_DEPENDENCIES "")
if(NOT BUILD_SHARED_LIBS)
  set(LIFTDYN_PRIVATE_DEPENDENCIES "find_dependency(SUNDIALS 6)\nfind_dependency(NLopt 2.7)\nfind_dependency(fmt)")
endif()
configure_package_config_file(cmake/liftdynConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/liftdynConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/liftdyn)
# While the major version is 0, every minor version may break the interface: a request for 0.1 accepts
# 0.1.x only (SameMajorVersion would accept 0.9).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(LIFTDYN_VERSION_COMPATIBILITY SameMinorVersion)
else()
  set(LIFTDYN_VERSION_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/liftdynConfigVersion.cmake
  COMPATIBILITY ${LIFTDYN_VERSION_COMPATIBILITY})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/liftdynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/liftdynConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/liftdyn COMPONENT Development)
# liftdyn.pc (cmake/liftdyn.pc.in), relocatable: its prefix is found from where the file lies. The
# static library's own dependencies go on Libs (every consumer links them); the shared one keeps them
# to itself.
file(RELATIVE_PATH LIFTDYN_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" LIFTDYN_PC_TO_PREFIX "${LIFTDYN_PC_TO_PREFIX}")
set(LIFTDYN_PC_DEPENDENCY_LIBS "-lsundials_cvode -lsundials_nvecserial -lsundials_sunmatrixdense -lsundials_sunlinsoldense")
if(BUILD_SHARED_LIBS)
  set(LIFTDYN_PC_LIBS "")
  set(LIFTDYN_PC_LIBS_PRIVATE "${LIFTDYN_PC_DEPENDENCY_LIBS}")
  set(LIFTDYN_PC_REQUIRES_PRIVATE "nlopt fmt")
  set(LIFTDYN_PC_REQUIRES "eigen3 >= 3.4")
else()
  set(LIFTDYN_PC_LIBS "${LIFTDYN_PC_DEPENDENCY_LIBS}")
  set(LIFTDYN_PC_LIBS_PRIVATE "")
  set(LIFTDYN_PC_REQUIRES_PRIVATE "")
  set(LIFTDYN_PC_REQUIRES "eigen3 >= 3.4, nlopt, fmt")
endif()
configure_file(cmake/liftdyn.pc.in ${CMAKE_CURRENT_BINARY_DIR}/liftdyn.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/liftdyn.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT Development)
