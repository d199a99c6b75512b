# api/ (docs/ARCHITECTURE.md): the library API, the one door the program (cli/)
# and the Python module (python/) go through: api/mrknee.h (installed), and the
# command line's files, figures and pictures (api/files.h, api/plots.h,
# api/pictures.h) and words (api/keys.h). Its headers speak biomech/'s scenario
# and run, the bound's and the studies' results, viz/'s image, io/'s figure and
# damper record and render/'s picture options, so those are PUBLIC; how it does
# its work is PRIVATE.
add_library(mrknee_api STATIC mrknee.cpp tools.cpp render.cpp files.cpp damper.cpp keys.cpp plots.cpp pictures.cpp)
target_include_directories(mrknee_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_api PUBLIC mrknee_biomech mrknee_bound mrknee_studies mrknee_sweeps mrknee_viz mrknee_io
                      mrknee_render
                      PRIVATE mrknee_base fmt::fmt mrknee_warnings)
mrknee_use_pch(mrknee_api)
