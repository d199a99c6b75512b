// The library API's pictures as files (README "Rendering"): what `mrknee render`
// writes from a recorded run directory, or from a scenario simulated first (kept
// as simulate keeps it): one frame, a strobe image, a PNG sequence, an MP4 video.
// How to draw is render/'s picture options (render::PictureOptions, the honest
// interface, exposed as is). api::render (api/mrknee.h) is the picture in memory.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "api/mrknee.h"
#include "render/picture.h"

namespace mrknee::api {

struct PicturesRequest : render::PictureOptions {
  std::string scenario_file, run_dir;  // one of them (neither: the default scenario, simulated)
  std::vector<std::string> sets;       // with run_dir, render.* keys only
  std::string out_file;                // the PNG of a frame or a strobe
  std::string frames_dir, video_file;
  double fps = 30, slowdown = 1;
};

// Draws and writes what the request asks for (a scenario or run_dir, not both;
// a strobe, or frames and a video: the command line checks its options first). say(line) is told each file
// written (and the run simulated first), warn(w) each warning of the scenario.
// Throws InputError (options, keys, files; in the command line's words),
// viz::BadInput (a view, a colour, a mesh), SimulationError (the scenario's run
// failed: its run directory is kept and named).
void drawPictures(const PicturesRequest& r, const std::function<void(const std::string&)>& say,
                  const std::function<void(const std::string&)>& warn);

}  // namespace mrknee::api
