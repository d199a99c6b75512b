# base/ (layer 0, docs/ARCHITECTURE.md): errors, version, units, random, csv.
# Plain C++, no Simbody: every other folder may use it, it uses none.
add_library(mrknee_base STATIC version.cpp random.cpp csv.cpp)
target_include_directories(mrknee_base PUBLIC ${PROJECT_SOURCE_DIR})
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS MRKNEE_VERSION="${PROJECT_VERSION}")
target_link_libraries(mrknee_base PRIVATE mrknee_warnings)
