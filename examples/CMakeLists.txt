# The example design tool as a consumer of the installed package:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.16)
project(liftdyn_examples LANGUAGES CXX)
find_package(liftdyn CONFIG REQUIRED)
add_executable(design_tool design_tool.cpp)
target_link_libraries(design_tool PRIVATE liftdyn::liftdyn)
