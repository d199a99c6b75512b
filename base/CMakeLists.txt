# base/ (layer 0, docs/ARCHITECTURE.md): errors, version, units, random, csv,
# the parallel runner.
# Plain C++, no Simbody: every other folder may use it, it uses none.
add_library(mrknee_base STATIC version.cpp random.cpp csv.cpp parallel.cpp)
target_include_directories(mrknee_base PUBLIC ${PROJECT_SOURCE_DIR})
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS MRKNEE_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(mrknee_base PRIVATE Threads::Threads mrknee_warnings)
