// The renderer's two GL programs (viz/renderer.cpp), compiled and linked in the
// current OSMesa context; std::runtime_error when the driver refuses them.
#pragma once

#include "viz/lazy_libs.h"

namespace mrknee::viz {

// Shades the meshes: lit by a key light and a fill, or flat.
GLuint meshProgram();
// Resolves a multisampled image of `samples` samples per pixel (each pixel their mean).
GLuint resolveProgram(int samples);

}  // namespace mrknee::viz
