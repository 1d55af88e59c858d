# A consumer of the installed package: proves find_package(liftdyn CONFIG) + liftdyn::liftdyn work.
cmake_minimum_required(VERSION 3.16)
project(liftdyn_consumer LANGUAGES CXX)
find_package(liftdyn CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE liftdyn::liftdyn)
