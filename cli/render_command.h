// `mrknee render (SCENARIO.yaml | --run DIR)`: pictures of the leg (viz/) from
// a recorded run, or from a scenario simulated first: one frame, a strobe
// image of the swing (of strides along the path, walking), a PNG sequence, an
// MP4 video (README "Rendering").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/picture.h"

namespace CLI {
class App;
}

namespace mrknee::cli {

struct RenderOptions : render::PictureOptions {
  std::string scenario_file, run_dir;  // one of them (neither: the default scenario, simulated)
  std::vector<std::string> sets;       // with --run, render.* keys only
  std::string out_file;                // the PNG of a frame or a strobe
  std::string frames_dir, video_file;
  double fps = 30, slowdown = 1;
  bool quiet = false;
};

int renderCommand(const RenderOptions& o);
void addRenderCommand(CLI::App& app, std::function<int()>& action);

}  // namespace mrknee::cli
