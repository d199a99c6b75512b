# `cmake --install build --prefix P` (issue 27; README "Install"):
#   P/bin/mrknee                          the program
#   P/lib/libmrknee.so                    the library API (api/mrknee.h) as one shared library
#   P/include/...                         api/mrknee.h and the headers it exposes (cmake/public_headers.cmake)
#   P/lib/cmake/mrknee/                   find_package(mrknee CONFIG): the imported target mrknee::mrknee
#   P/lib/python3/dist-packages/mrknee/   the Python package, where Debian's python3 looks for that prefix
#   P/share/mrknee/meshes/                the built-in meshes (viz/CMakeLists.txt), found relative to the code
# Nothing installed refers to the checkout or the build tree.
include(CMakePackageConfigHelpers)

# The installed library: the objects of every static library behind the API,
# compiled once (-fPIC, top CMakeLists.txt) and linked again into one shared
# object. Linking mrknee_api PRIVATE brings their external libraries; its
# archives add nothing, every symbol being defined by the objects already.
set(MRKNEE_API_LIBRARIES mrknee_api mrknee_biomech mrknee_bound mrknee_studies mrknee_sweeps mrknee_viz mrknee_io
    mrknee_render mrknee_base mrknee_geometry mrknee_gaits mrknee_actuators mrknee_controllers)
set(mrknee_objects "")
foreach(lib ${MRKNEE_API_LIBRARIES})
  list(APPEND mrknee_objects $<TARGET_OBJECTS:${lib}>)
endforeach()
add_library(mrknee_lib SHARED ${mrknee_objects})
target_link_libraries(mrknee_lib PRIVATE mrknee_api)
set_target_properties(mrknee_lib PROPERTIES OUTPUT_NAME mrknee EXPORT_NAME mrknee
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# What a user of the headers needs: Eigen and nlohmann_json (header-only, found
# by the package config) and Simbody, with NDEBUG as the library was built
# (docs/ARCHITECTURE.md, "Platform facts" 1); Simbody is added by the config.
target_include_directories(mrknee_lib INTERFACE $<INSTALL_INTERFACE:include>)
target_link_libraries(mrknee_lib INTERFACE $<INSTALL_INTERFACE:Eigen3::Eigen> $<INSTALL_INTERFACE:nlohmann_json::nlohmann_json>)
if(_simbody_ndebug)
  target_compile_options(mrknee_lib INTERFACE $<INSTALL_INTERFACE:-DNDEBUG>)
else()
  target_compile_options(mrknee_lib INTERFACE $<INSTALL_INTERFACE:-UNDEBUG>)
endif()

# Simbody. Debian's libsimbody3.7 (in the system's library directory) is a
# dependency (the Debian package names it). The Release build that ./mrknee.sh
# makes in its cache (README "Quick start") is not on other machines, and has
# the same soname as Debian's, whose State layout differs (NDEBUG): it is
# installed with mrknee, its three libraries in P/lib/mrknee/ (private, beside
# no system library) and its headers in P/include/mrknee/simbody/, and every
# installed binary finds it through an $ORIGIN-relative RUNPATH.
get_target_property(_simtk_configs SimTKcommon IMPORTED_CONFIGURATIONS)
list(GET _simtk_configs 0 _simtk_config)
set(MRKNEE_SIMBODY_LIBS "")
foreach(t SimTKsimbody SimTKmath SimTKcommon)
  get_target_property(loc ${t} IMPORTED_LOCATION_${_simtk_config})
  list(APPEND MRKNEE_SIMBODY_LIBS "${loc}")
endforeach()
list(GET MRKNEE_SIMBODY_LIBS 0 _simtk_first)
get_filename_component(_simtk_dir "${_simtk_first}" DIRECTORY)
if(_simtk_dir IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES OR _simtk_dir MATCHES "^/usr/lib")
  set(MRKNEE_BUNDLE_SIMBODY OFF)
else()
  set(MRKNEE_BUNDLE_SIMBODY ON)
endif()
message(STATUS "install: Simbody ${MRKNEE_SIMBODY_BUILD}, bundled into the install: ${MRKNEE_BUNDLE_SIMBODY}")

if(MRKNEE_BUNDLE_SIMBODY)
  set_target_properties(mrknee PROPERTIES INSTALL_RPATH "$ORIGIN/../lib/mrknee")
  set_target_properties(mrknee_lib PROPERTIES INSTALL_RPATH "$ORIGIN/mrknee")
  if(TARGET _mrknee)
    set_target_properties(_mrknee PROPERTIES INSTALL_RPATH "$ORIGIN/../../../mrknee")
  endif()
  set(_bundled "")
  foreach(loc ${MRKNEE_SIMBODY_LIBS})
    get_filename_component(real "${loc}" REALPATH)
    get_filename_component(name "${real}" NAME)
    install(FILES "${real}" DESTINATION lib/mrknee COMPONENT runtime)
    list(APPEND _bundled "${name}")
  endforeach()
  # Their RUNPATH names the cache directory of the machine that built them: made
  # $ORIGIN (they need one another, and Debian's LAPACK from the system).
  install(CODE "foreach(f ${_bundled})
    file(RPATH_SET FILE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/mrknee/\${f}\" NEW_RPATH \"\$ORIGIN\")
  endforeach()" COMPONENT runtime)
  install(DIRECTORY "${Simbody_INCLUDE_DIR}/" DESTINATION include/mrknee/simbody COMPONENT runtime)
  set(MRKNEE_SIMBODY_BUNDLED_NAMES "${_bundled}")
endif()

install(TARGETS mrknee RUNTIME DESTINATION bin COMPONENT runtime)
install(TARGETS mrknee_lib EXPORT mrkneeTargets LIBRARY DESTINATION lib COMPONENT runtime)
include(${CMAKE_CURRENT_LIST_DIR}/public_headers.cmake)
# The C plugin controllers' header (issue 26; README "Bring your own controller"),
# beside the bundled Simbody's headers: P/include/mrknee/mrknee_controller.h. A
# plugin needs nothing else of mrknee.
install(FILES ${PROJECT_SOURCE_DIR}/controllers/include/mrknee_controller.h DESTINATION include/mrknee COMPONENT runtime)
foreach(h ${MRKNEE_PUBLIC_HEADERS})
  get_filename_component(d ${h} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${h} DESTINATION include/${d} COMPONENT runtime)
endforeach()

install(EXPORT mrkneeTargets NAMESPACE mrknee:: DESTINATION lib/cmake/mrknee COMPONENT runtime)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mrkneeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/mrkneeConfig.cmake INSTALL_DESTINATION lib/cmake/mrknee)
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/mrkneeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/mrkneeConfig.cmake ${PROJECT_BINARY_DIR}/cmake/mrkneeConfigVersion.cmake
        DESTINATION lib/cmake/mrknee COMPONENT runtime)

# The Python package, where Debian's python3 finds it for the prefix
# (/usr/lib/python3/dist-packages in the Debian package).
if(TARGET _mrknee)
  install(TARGETS _mrknee LIBRARY DESTINATION lib/python3/dist-packages/mrknee COMPONENT runtime)
  # The package's Python files and stubs, whichever there are (python/mrknee/).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/mrknee/ DESTINATION lib/python3/dist-packages/mrknee COMPONENT runtime
          FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
endif()

include(${CMAKE_CURRENT_LIST_DIR}/package.cmake)

# The tests of the install (tests/install_test.py). They need the whole build
# (`./mrknee.sh test` builds it all) and the Python module, so not in the
# sanitized build, which makes neither (.ci/sanitize).
if(MRKNEE_TESTS AND TARGET _mrknee)
  set(_install_test ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/install_test.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  foreach(t setup prefix slurm deb dpkg)
    add_test(NAME install.${t} COMMAND ${_install_test} ${t})
  endforeach()
  # The bundled Simbody's directory: no installed file may name it.
  set_tests_properties(install.setup install.prefix install.slurm install.deb install.dpkg PROPERTIES TIMEOUT 600
                       ENVIRONMENT "MRKNEE_SIMBODY_LIBDIR=$<$<BOOL:${MRKNEE_BUNDLE_SIMBODY}>:${_simtk_dir}>")
  # install.setup compares the installed headers with what api/mrknee.h includes (the compiler's -MM).
  get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  string(REPLACE ";" ":" _system_inc "${Simbody_INCLUDE_DIR};${_eigen_inc}")
  set_tests_properties(install.setup PROPERTIES FIXTURES_SETUP mrknee_prefix
                       ENVIRONMENT "MRKNEE_SIMBODY_LIBDIR=$<$<BOOL:${MRKNEE_BUNDLE_SIMBODY}>:${_simtk_dir}>;MRKNEE_CXX=${CMAKE_CXX_COMPILER};MRKNEE_SYSTEM_INCLUDES=${_system_inc}")
  set_tests_properties(install.prefix install.slurm PROPERTIES FIXTURES_REQUIRED mrknee_prefix)
  set_tests_properties(install.deb PROPERTIES FIXTURES_SETUP mrknee_deb)
  # As root only (skipped otherwise, or when a mrknee package is installed already); it purges the package.
  set_tests_properties(install.dpkg PROPERTIES FIXTURES_REQUIRED mrknee_deb SKIP_RETURN_CODE 77)
endif()
