// Pictures of a recorded run (layer render/, docs/ARCHITECTURE.md): which
// instants to draw, the camera, the strobe image and the single frame, over
// viz/'s renderer. The command line (`mrknee render`) and the library API
// (api::render) both draw through here; neither owns how a picture is made.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "biomech/scenario.h"
#include "viz/viz.h"

namespace mrknee::render {

// How to draw: the instants (a frame, a strobe, a span of strides) and the
// camera. Bad values throw InputError naming the option (--cycle, --strides,
// --from-percent), as the command line spells them.
struct PictureOptions {
  double at_percent = -1, at_time_s = -1;
  int cycle = 0;                       // 1-based; 0 = the last
  int strides = 1;                     // the strobe, frames or video cover this many cycles, ending with `cycle`
  int strobe = 0;                      // instants of a strobe image (0: none)
  double from_percent = -1, to_percent = -1;  // the span of a strobe, frames or video
  int width = 1280, height = 720, samples = 4;
  std::string view = "side";
  bool perspective = false;
  double fov_deg = 30, distance_m = 0;  // 0: fitted
  std::vector<double> target_m;         // empty: fitted
  std::string background = "#ffffff";
  bool track = false;  // frames and video: the target follows the hip's x
  bool no_overlay = false, no_ghost = false;
  bool no_markers = false;  // walking: no ground reaction arrow, no hip dot
};

// A scenario and the poses recorded from it.
struct Recording {
  biomech::Scenario scenario;
  std::vector<viz::Pose> poses;
};

// The instants to draw, as times.
struct Span {
  double t0, t1;
};

// What every picture of a recording needs: the renderer of its scene and how to draw it.
struct Drawing {
  std::unique_ptr<viz::Renderer> renderer;
  viz::DrawOptions draw;
  bool walking = false, markers = false;
};

Drawing drawingOf(const PictureOptions& o, const Recording& rec);

// --from-percent of the first cycle .. --to-percent of the last, within what was recorded.
Span spanOf(const Recording& rec, const PictureOptions& o, double default_from);
// Where a strobe starts by default: the bench's and the swing replays' toe-off
// (a strobe of the swing); whole-cycle walking, the stride's start.
double strobeStartPercent(const biomech::Scenario& s);
// One camera for everything shown, fitted to it unless the options fix it.
// Tracking: fitted to the leg relative to its hip, which the target follows.
viz::Camera cameraFor(const PictureOptions& o, const Recording& rec, const std::vector<viz::Pose>& shown,
                      bool tracking = false);
// The leg, and (ghost) the reference leg translucent behind it.
std::vector<viz::LegInstance> legAndGhost(const viz::Pose& p, bool ghost);
// The overlay of a frame; walking adds the ground reaction and the legend.
std::vector<std::string> frameOverlay(const Recording& rec, const viz::Pose& p, bool markers);

// The strobe image: o.strobe instants of the span, older ones fading.
viz::Image strobeImage(const PictureOptions& o, const Recording& rec, Drawing& d);
// One frame: at o.at_time_s, o.at_percent, or the cycle's peak knee flexion.
viz::Image frameImage(const PictureOptions& o, const Recording& rec, Drawing& d, viz::Pose* drawn = nullptr);

// One still picture of a recording (the library API's render): a strobe when
// o.strobe > 0, else the frame at o.at_time_s, o.at_percent or the cycle's peak
// knee flexion, exactly as `mrknee render` draws it; nothing is written.
viz::Image renderStill(const PictureOptions& o, const biomech::Scenario& s, std::vector<viz::Pose> poses);
// The frames of a sequence: the recording at t0, t0 + step, ... up to t1. A last
// frame at the end of a cycle is labelled 100 %, not the next cycle's 0 %.
std::vector<viz::Pose> sequencePoses(const std::vector<viz::Pose>& recording, double t0, double t1, double step);

}  // namespace mrknee::render
