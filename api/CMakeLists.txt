# api/ (docs/ARCHITECTURE.md): the library API, api/mrknee.h, the one door the
# program (cli/) and the Python module (python/) go through. Its header speaks
# biomech/'s scenario and run, the bound's and the studies' results and viz/'s
# image, so those
# are PUBLIC; how it does its work (file formats, pictures) is PRIVATE.
add_library(mrknee_api STATIC mrknee.cpp tools.cpp render.cpp files.cpp damper.cpp)
target_include_directories(mrknee_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_api PUBLIC mrknee_biomech mrknee_bound mrknee_studies mrknee_sweeps mrknee_viz
                      PRIVATE mrknee_io mrknee_render mrknee_base fmt::fmt mrknee_warnings)
mrknee_use_pch(mrknee_api)
