add_library(mrknee_geometry STATIC linkage.cpp variants.cpp)
target_include_directories(mrknee_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_geometry PUBLIC Eigen3::Eigen PRIVATE mrknee_base mrknee_warnings)

# The geometry comparison over scenarios and their gaits (geometry/study.h):
# variants files in, CSV and plots out. A target of its own so that
# mrknee_geometry stays pure math (Eigen only) below actuators/ and biomech/.
add_library(mrknee_geometry_study STATIC variants_file.cpp study.cpp)
target_link_libraries(mrknee_geometry_study PUBLIC mrknee_geometry mrknee_biomech mrknee_io
                      PRIVATE yaml-cpp fmt::fmt mrknee_warnings)
mrknee_use_pch(mrknee_geometry_study)
