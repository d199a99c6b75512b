# viz/: headless rendering (assimp meshes, OSMesa). The renderer comes with the
# rendering issue; the folder is reserved so that dependencies stay one way.
