# viz/: headless rendering (assimp meshes, OSMesa). The renderer comes with the
# rendering issue; the folder is reserved so that dependencies stay one way.
add_library(mrknee_viz INTERFACE)
target_link_libraries(mrknee_viz INTERFACE mrknee_geometry)
