add_library(mrknee_geometry STATIC linkage.cpp variants.cpp)
target_include_directories(mrknee_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_geometry PUBLIC Eigen3::Eigen PRIVATE mrknee_base mrknee_warnings)

