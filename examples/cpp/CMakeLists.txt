# A program over the installed library (issue 27):
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=P && cmake --build build-example
cmake_minimum_required(VERSION 3.22)
project(mrknee_example CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mrknee 0.1 CONFIG REQUIRED)
add_executable(run_scenario run_scenario.cpp)
target_link_libraries(run_scenario PRIVATE mrknee::mrknee)
