# libFuzzer harnesses (configure with clang and -DLIFTDYN_FUZZ=ON; scripts/fuzz.sh builds and runs
# them on the seed corpora under tests/fuzz/corpus/).
foreach(harness lift_data_fuzz pendulum_fuzz uncertainty_spec_fuzz length_profile_fuzz)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE liftdyn::liftdyn liftdyn_warnings)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(cli_fuzz cli_fuzz.cpp ${PROJECT_SOURCE_DIR}/apps/liftdyn/main.cpp)
target_compile_definitions(cli_fuzz PRIVATE LIFTDYN_CLI_NO_MAIN)
target_link_libraries(cli_fuzz PRIVATE liftdyn_cli_commands liftdyn_warnings)
target_link_options(cli_fuzz PRIVATE -fsanitize=fuzzer)
