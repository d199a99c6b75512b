# render/ (docs/ARCHITECTURE.md): the scene and the pictures of a recorded run
# (frame, strobe, the instants of a sequence) over viz/; used by the library
# API and the program alike.
add_library(mrknee_render STATIC scene.cpp picture.cpp)
target_include_directories(mrknee_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_render PUBLIC mrknee_viz mrknee_biomech PRIVATE mrknee_base fmt::fmt mrknee_warnings)
mrknee_use_pch(mrknee_render)
