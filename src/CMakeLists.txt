file(GLOB_RECURSE LIFTDYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# Files embedded in the library as `const char* const NAME` (cmake/embed_file.cmake): the bundled lifts
# file, the published values and the templates of the reproduction report (docs/report/NAME.md.in as
# kReportTemplate_NAME).
set(LIFTDYN_EMBEDDED_SOURCES)
function(liftdyn_embed input name)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${name}.cpp)
  file(RELATIVE_PATH label ${PROJECT_SOURCE_DIR} ${input})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DNAME=${name}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    COMMENT "Embedding ${label}")
  set(LIFTDYN_EMBEDDED_SOURCES ${LIFTDYN_EMBEDDED_SOURCES} ${output} PARENT_SCOPE)
endfunction()
liftdyn_embed(${PROJECT_SOURCE_DIR}/data/ship_lifts.csv kBundledLiftsCsv)
liftdyn_embed(${PROJECT_SOURCE_DIR}/data/published_values.csv kPublishedValuesCsv)
file(GLOB LIFTDYN_REPORT_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/report/*.md.in)
foreach(template ${LIFTDYN_REPORT_TEMPLATES})
  get_filename_component(stem ${template} NAME)
  string(REPLACE ".md.in" "" stem ${stem})
  liftdyn_embed(${template} kReportTemplate_${stem})
endforeach()

add_library(liftdyn ${LIFTDYN_SOURCES} ${LIFTDYN_EMBEDDED_SOURCES})
add_library(liftdyn::liftdyn ALIAS liftdyn)
target_compile_features(liftdyn PUBLIC cxx_std_17)
# liftdyn/version.hpp is generated from cmake/version.hpp.in into the build tree (and installed).
set(LIFTDYN_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${LIFTDYN_GENERATED_INCLUDE_DIR}/liftdyn/version.hpp @ONLY)
install(FILES ${LIFTDYN_GENERATED_INCLUDE_DIR}/liftdyn/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/liftdyn
  COMPONENT Development)
target_include_directories(liftdyn PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${LIFTDYN_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftdyn
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared NLopt::nlopt fmt::fmt
          $<BUILD_INTERFACE:liftdyn_warnings>)
set_target_properties(liftdyn PROPERTIES POSITION_INDEPENDENT_CODE ON VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
# Components: Runtime (the shared library, the program, the data files) and Development (headers, the
# static library or the .so link, the CMake package and liftdyn.pc).
install(TARGETS liftdyn EXPORT liftdynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime NAMELINK_COMPONENT Development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
