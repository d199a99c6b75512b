// `mrknee render (SCENARIO.yaml | --run DIR)`: pictures of the leg (viz/) from
// a recorded run, or from a scenario simulated first: one frame, a strobe
// image of the swing (of strides along the path, walking), a PNG sequence, an
// MP4 video (README "Rendering"), drawn and written by api::drawPictures.
#pragma once

#include <functional>

#include "api/pictures.h"

namespace CLI {
class App;
}

namespace mrknee::cli {

struct RenderOptions : api::PicturesRequest {
  bool quiet = false;
};

int renderCommand(const RenderOptions& o);
void addRenderCommand(CLI::App& app, std::function<int()>& action);

}  // namespace mrknee::cli
