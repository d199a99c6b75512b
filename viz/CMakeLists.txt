# viz/: headless rendering (assimp meshes, OSMesa, libpng, FreeType, ffmpeg).
# No Simbody here, so no precompiled header and no -UNDEBUG.
find_package(PkgConfig REQUIRED)
# docs/ARCHITECTURE.md, "Platform facts" 2: link libOSMesa alone, never libGL.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(mrknee_viz STATIC part_frames.cpp body.cpp camera.cpp mesh.cpp renderer.cpp gl_programs.cpp scene_geometry.cpp overlay.cpp png.cpp video.cpp timeseries.cpp
            lazy_libs.cpp)
target_include_directories(mrknee_viz PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa and assimp are opened on first use (lazy_libs.h: they were most of the
# program's start): their headers only, and their sonames, read here from the
# libraries found.
function(mrknee_soname out lib)
  get_filename_component(real "${lib}" REALPATH)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p "${real}" OUTPUT_VARIABLE dump RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT dump MATCHES "SONAME +([^\n ]+)")
    message(FATAL_ERROR "cannot read the soname of ${lib}")
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
find_library(MRKNEE_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS})
mrknee_soname(osmesa_soname "${MRKNEE_OSMESA_LIBRARY}")
get_target_property(assimp_library assimp::assimp LOCATION)
mrknee_soname(assimp_soname "${assimp_library}")
target_compile_definitions(mrknee_viz PRIVATE MRKNEE_OSMESA_SONAME="${osmesa_soname}" MRKNEE_ASSIMP_SONAME="${assimp_soname}")
target_include_directories(mrknee_viz SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS}
                           $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mrknee_viz PUBLIC mrknee_geometry Eigen3::Eigen
                      PRIVATE mrknee_base ${CMAKE_DL_LIBS} PNG::PNG Freetype::Freetype fmt::fmt mrknee_warnings)
# The built-in meshes are found relative to the code's file (viz/mesh.cpp,
# builtInMeshDir), never through the source tree: the build tree gets a copy at
# the place an install has them, PREFIX/share/mrknee/meshes.
file(GLOB mrknee_meshes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshes/*.obj)
foreach(m ${mrknee_meshes})
  get_filename_component(name ${m} NAME)
  configure_file(${m} ${PROJECT_BINARY_DIR}/share/mrknee/meshes/${name} COPYONLY)
endforeach()
install(FILES ${mrknee_meshes} DESTINATION share/mrknee/meshes COMPONENT runtime)

# Regenerates viz/meshes/ (run by hand: build/viz/mrknee_make_meshes viz/meshes).
add_executable(mrknee_make_meshes tools/make_meshes.cpp)
target_link_libraries(mrknee_make_meshes PRIVATE mrknee_warnings)
