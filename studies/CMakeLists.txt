# studies/ (docs/ARCHITECTURE.md): runs and analyses over many scenarios. The
# geometry comparison over scenarios and their gaits (studies/geometry_study.h):
# variants in, CSV and plots out.
add_library(mrknee_studies STATIC geometry_study.cpp)
target_include_directories(mrknee_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_studies PUBLIC mrknee_geometry mrknee_biomech mrknee_io
                      PRIVATE fmt::fmt mrknee_warnings)
mrknee_use_pch(mrknee_studies)
# The sweeps (studies/sweeps/, target mrknee_sweeps): many conditions of one scenario.
add_subdirectory(sweeps)
