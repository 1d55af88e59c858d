# The commands are a library shared by the program (main.cpp) and the command-line fuzz harness
# (tests/fuzz/cli_fuzz.cpp, which compiles main.cpp with LIFTDYN_CLI_NO_MAIN and calls run()).
file(GLOB LIFTDYN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LIFTDYN_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(liftdyn_cli_commands STATIC ${LIFTDYN_APP_SOURCES})
# Unity batches: each command file costs mostly CLI11's header-only code, compiled once per batch
# instead of once per file (the 25 files in batches of 9: about a quarter of the CPU time).
set_target_properties(liftdyn_cli_commands PROPERTIES UNITY_BUILD ${LIFTDYN_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 9)
target_link_libraries(liftdyn_cli_commands PUBLIC liftdyn::liftdyn CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json PRIVATE liftdyn_warnings)
add_executable(liftdyn_cli main.cpp)
set_target_properties(liftdyn_cli PROPERTIES OUTPUT_NAME liftdyn)
target_link_libraries(liftdyn_cli PRIVATE liftdyn_cli_commands liftdyn_warnings)
# MPI (Open MPI from Debian's libopenmpi-dev) where CMake finds it: uncertainty, sobol and sweep then
# shard their work over the ranks of mpirun; without it the program is the same with one rank.
option(LIFTDYN_WITH_MPI "Build the program with MPI when CMake finds it" ON)
if(LIFTDYN_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(liftdyn_cli_commands PUBLIC MPI::MPI_CXX)
  target_compile_definitions(liftdyn_cli_commands PUBLIC LIFTDYN_WITH_MPI=1)
  message(STATUS "liftdyn: building with MPI ${MPI_CXX_VERSION}")
endif()
set(LIFTDYN_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
set(LIFTDYN_HAVE_MPI "${MPI_CXX_FOUND}" PARENT_SCOPE)
# OPTIONAL: a tree where only the library was built (cmake --build --target liftdyn) still installs.
install(TARGETS liftdyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime OPTIONAL)
