# The Debian package (issue 27): `cpack -G DEB` in the build tree, or
# `./mrknee.sh package`. It holds what `cmake --install` installs
# (cmake/install.cmake), under /usr.
set(CPACK_PACKAGE_NAME mrknee)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR mrknee)
set(CPACK_PACKAGE_CONTACT "mrknee developers <mrknee@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulator of magnetorheological prosthetic knees (Simbody)")
set(CPACK_PACKAGE_DESCRIPTION "The program mrknee, the library API with its headers and CMake package, and the Python module.")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The libraries the binaries link: dpkg-shlibdeps names their packages
# (libsimbody3.7 for Debian's Simbody; LAPACK, yaml-cpp, fmt, IPOPT, libpng, ...).
# A bundled Simbody (cmake/install.cmake) is private to the package.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(MRKNEE_BUNDLE_SIMBODY)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS /usr/lib/mrknee)
endif()

# What dpkg-shlibdeps cannot see: OSMesa and assimp, opened on first use by
# soname (viz/lazy_libs.h), and what the program runs or reads: the Debian
# packages that own the files found at configure time.
function(mrknee_owning_package out file)
  get_filename_component(real "${file}" REALPATH)
  execute_process(COMMAND dpkg-query -S "${real}" OUTPUT_VARIABLE owner RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0 OR NOT owner MATCHES "^([^:, ]+)")
    message(FATAL_ERROR "package: no Debian package owns ${real} (needed at run time)")
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
find_program(DPKG_QUERY dpkg-query)
if(DPKG_QUERY)
  mrknee_owning_package(_osmesa_pkg "${MRKNEE_OSMESA_LIBRARY}")
  find_package(assimp REQUIRED)  # its imported target is local to viz/
  get_target_property(_assimp_lib assimp::assimp LOCATION)
  mrknee_owning_package(_assimp_pkg "${_assimp_lib}")
  # Python: the module is built for this interpreter's minor version (Python3_EXECUTABLE, top CMakeLists.txt).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  math(EXPR _py_next "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "${_osmesa_pkg}, ${_assimp_pkg}, fonts-dejavu-core, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${_py_next}), python3-numpy")
endif()
# The run plots (gnuplot), videos (ffmpeg), Python tables (pandas); building
# against the headers (Eigen, nlohmann_json: cmake/mrkneeConfig.cmake.in).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, ffmpeg, python3-pandas")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, nlohmann-json3-dev, cmake, g++")
include(CPack)
