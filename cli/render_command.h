// `mrknee render (SCENARIO.yaml | --run DIR)`: pictures of the leg (viz/) from
// a recorded run, or from a scenario simulated first: one frame, a strobe
// image of the swing (of strides along the path, walking), a PNG sequence, an
// MP4 video (README "Rendering").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "biomech/run.h"
#include "viz/viz.h"

namespace CLI {
class App;
}

namespace mrknee::cli {

struct RenderOptions {
  std::string scenario_file, run_dir;  // one of them (neither: the default scenario, simulated)
  std::vector<std::string> sets;       // with --run, render.* keys only
  std::string out_file;                // the PNG of a frame or a strobe
  double at_percent = -1, at_time_s = -1;
  int cycle = 0;                       // 1-based; 0 = the last
  int strides = 1;                     // the strobe, frames or video cover this many cycles, ending with `cycle`
  int strobe = 0;                      // instants of a strobe image (0: none)
  double from_percent = -1, to_percent = -1;  // the span of a strobe, frames or video
  std::string frames_dir, video_file;
  double fps = 30, slowdown = 1;
  int width = 1280, height = 720, samples = 4;
  std::string view = "side";
  bool perspective = false;
  double fov_deg = 30, distance_m = 0;  // 0: fitted
  std::vector<double> target_m;         // empty: fitted
  std::string background = "#ffffff";
  bool track = false;  // frames and video: the target follows the hip's x
  bool no_overlay = false, no_ghost = false, quiet = false;
  bool no_markers = false;  // walking: no ground reaction arrow, no hip dot
};

int renderCommand(const RenderOptions& o);
// One still picture of a recording (the library API's render): a strobe when
// o.strobe > 0, else the frame at o.at_time_s, o.at_percent or the cycle's peak
// knee flexion, exactly as renderCommand draws it; nothing is written.
viz::Image renderStill(const RenderOptions& o, const biomech::Scenario& s, std::vector<viz::Pose> poses);
// The frames of a sequence: the recording at t0, t0 + step, ... up to t1. A last
// frame at the end of a cycle is labelled 100 %, not the next cycle's 0 %.
std::vector<viz::Pose> sequencePoses(const std::vector<viz::Pose>& recording, double t0, double t1, double step);
void addRenderCommand(CLI::App& app, std::function<int()>& action);

// What viz/ needs from a scenario and its recording: the scene (dimensions,
// meshes, colours, terrain) and the poses with the hip where the run had it:
// recorded (mode walk, with the ground reaction), on the prescribed path (mode
// swing), fixed (bench).
viz::SceneDesc sceneOf(const biomech::Scenario& s);
std::vector<viz::Pose> posesOf(const biomech::RunResult& r);
void placeHip(const biomech::Scenario& s, std::vector<viz::Pose>& poses, const gaits::GaitCurves* gait = nullptr);

}  // namespace mrknee::cli
