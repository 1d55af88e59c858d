file(GLOB_RECURSE LIFTDYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

set(bundled_cpp ${CMAKE_CURRENT_BINARY_DIR}/bundled_lifts.cpp)
add_custom_command(OUTPUT ${bundled_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/data/ship_lifts.csv -DOUTPUT=${bundled_cpp}
          -DNAME=kBundledLiftsCsv -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/ship_lifts.csv ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
  COMMENT "Embedding data/ship_lifts.csv")

add_library(liftdyn ${LIFTDYN_SOURCES} ${bundled_cpp})
add_library(liftdyn::liftdyn ALIAS liftdyn)
target_compile_features(liftdyn PUBLIC cxx_std_17)
# liftdyn/version.hpp is generated from cmake/version.hpp.in into the build tree (and installed).
set(LIFTDYN_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${LIFTDYN_GENERATED_INCLUDE_DIR}/liftdyn/version.hpp @ONLY)
install(FILES ${LIFTDYN_GENERATED_INCLUDE_DIR}/liftdyn/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/liftdyn)
target_include_directories(liftdyn PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${LIFTDYN_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftdyn
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared NLopt::nlopt fmt::fmt nlohmann_json::nlohmann_json
          $<BUILD_INTERFACE:liftdyn_warnings>)
set_target_properties(liftdyn PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS liftdyn EXPORT liftdynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
