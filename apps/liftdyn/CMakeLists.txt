file(GLOB LIFTDYN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(liftdyn_cli ${LIFTDYN_APP_SOURCES})
set_target_properties(liftdyn_cli PROPERTIES OUTPUT_NAME liftdyn)
target_link_libraries(liftdyn_cli PRIVATE liftdyn::liftdyn CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  liftdyn_warnings)
install(TARGETS liftdyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
