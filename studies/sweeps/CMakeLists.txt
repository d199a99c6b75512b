# studies/sweeps/ (a study, docs/ARCHITECTURE.md "Layers"): grid, list and Monte
# Carlo expansion, the parallel runner, shards, resume, merge, the results table
# and its plots.
add_library(mrknee_sweeps STATIC spec.cpp results.cpp engine.cpp merge.cpp plots.cpp)
target_include_directories(mrknee_sweeps PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mrknee_sweeps PUBLIC mrknee_base mrknee_biomech mrknee_bound mrknee_io nlohmann_json::nlohmann_json
                      PRIVATE Threads::Threads yaml-cpp fmt::fmt mrknee_warnings)
mrknee_use_pch(mrknee_sweeps)
