# The passivity bound (IPOPT from Debian's coinor-libipopt-dev, found by pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(mrknee_bound STATIC plant.cpp shooting.cpp ipopt_solve.cpp bound.cpp)
target_include_directories(mrknee_bound PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_bound PUBLIC mrknee_biomech PRIVATE PkgConfig::IPOPT mrknee_warnings)
mrknee_use_pch(mrknee_bound)
