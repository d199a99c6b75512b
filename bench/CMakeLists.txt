find_package(benchmark REQUIRED)
add_executable(mrknee_bench bench_simulate.cpp)
target_link_libraries(mrknee_bench PRIVATE mrknee_biomech benchmark::benchmark mrknee_warnings)
mrknee_use_pch(mrknee_bench)
