# The commands are a library shared by the program (main.cpp) and the command-line fuzz harness
# (tests/fuzz/cli_fuzz.cpp, which compiles main.cpp with LIFTDYN_CLI_NO_MAIN and calls run()).
file(GLOB LIFTDYN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LIFTDYN_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(liftdyn_cli_commands STATIC ${LIFTDYN_APP_SOURCES})
target_link_libraries(liftdyn_cli_commands PUBLIC liftdyn::liftdyn CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json PRIVATE liftdyn_warnings)
add_executable(liftdyn_cli main.cpp)
set_target_properties(liftdyn_cli PROPERTIES OUTPUT_NAME liftdyn)
target_link_libraries(liftdyn_cli PRIVATE liftdyn_cli_commands liftdyn_warnings)
install(TARGETS liftdyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
