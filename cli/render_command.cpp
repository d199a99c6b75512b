#include "cli/render_command.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "api/files.h"
#include "base/errors.h"

namespace mrknee::cli {

namespace fs = std::filesystem;

int renderCommand(const RenderOptions& o) {
  std::string origin = o.scenario_file;
  try {
    if (!o.run_dir.empty() && !o.scenario_file.empty()) throw InputError("give a scenario or --run DIR, not both");
    if (o.target_m.size() != 0 && o.target_m.size() != 3) throw InputError("--target: expected x,y,z in metres");
    if (o.at_percent >= 0 && o.at_time_s >= 0) throw InputError("give --at-percent or --at-time, not both");
    if (o.strobe > 0 && (!o.frames_dir.empty() || !o.video_file.empty()))
      throw InputError("--strobe makes one picture: run --frames or --video separately");
    if (!o.run_dir.empty()) origin = (fs::path(o.run_dir) / "scenario.yaml").string();
    api::drawPictures(
        o,
        [&o](const std::string& line) {
          if (!o.quiet) std::cout << line << "\n";
        },
        [](const std::string& w) { std::cerr << "mrknee: warning: " << w << "\n"; });
    return 0;
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << api::locateKeyError(origin, e.what()) << "\n";
    return 2;
  } catch (const viz::BadInput& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  } catch (const SimulationError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 3;
  } catch (const std::invalid_argument& e) {  // the libraries' own checks (gait names, ...)
    std::cerr << "mrknee: " << (origin.empty() ? "scenario" : origin) << ": " << e.what() << "\n";
    return 2;
  }
}

void addRenderCommand(CLI::App& app, std::function<int()>& action) {
  auto o = std::make_shared<RenderOptions>();
  auto* sub = app.add_subcommand("render", "pictures of the leg: a frame, a strobe of the swing, frames, a video");
  sub->add_option("scenario", o->scenario_file, "scenario YAML file, simulated first (or use --run)")
      ->check(CLI::ExistingFile);
  sub->add_option("--run", o->run_dir, "a run directory of mrknee simulate: drawn without simulating again");
  sub->add_option("--set", o->sets, "override a key (with --run: render.* keys only; repeatable)");
  sub->add_option("--out", o->out_file, "PNG of the frame or strobe (default DIR/render.png with --run, else render.png)");
  sub->add_option("--at-percent", o->at_percent, "the frame at this gait percent of the cycle (default: peak flexion)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--at-time", o->at_time_s, "the frame at this time (s)")->check(CLI::NonNegativeNumber);
  sub->add_option("--cycle", o->cycle, "which gait cycle, from 1 (default: the last)")->check(CLI::PositiveNumber);
  sub->add_option("--strides", o->strides, "the strobe, frames or video span this many cycles, ending with --cycle")
      ->check(CLI::PositiveNumber);
  sub->add_option("--strobe", o->strobe, "one picture of N instants of the swing (walking: along the path), older ones fading")
      ->check(CLI::Range(1, 100));
  sub->add_option("--from-percent", o->from_percent, "start of the strobe, frames or video (default: toe-off / 0)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--to-percent", o->to_percent, "end of the strobe, frames or video (default 100)")
      ->check(CLI::Range(0.0, 100.0));
  sub->add_option("--frames", o->frames_dir, "write a PNG sequence DIR/frame_00000.png, ...");
  sub->add_option("--video", o->video_file, "write an MP4 video (H.264, through the ffmpeg program)");
  sub->add_option("--fps", o->fps, "frames per second of the sequence and video (default 30)")->check(CLI::Range(1.0, 1000.0));
  sub->add_option("--slowdown", o->slowdown, "slow motion factor (default 1: real time)")->check(CLI::Range(0.01, 1000.0));
  sub->add_option("--width", o->width, "image width in pixels (default 1280)")->check(CLI::Range(16, 8192));
  sub->add_option("--height", o->height, "image height in pixels (default 720)")->check(CLI::Range(16, 8192));
  sub->add_option("--samples", o->samples, "multisampling (default 4; 1 = none)")->check(CLI::Range(1, 16));
  sub->add_option("--camera", o->view, "side (default), front, back, top, iso")
      ->check(CLI::IsMember({"side", "front", "back", "top", "iso"}));
  sub->add_flag("--perspective,!--ortho", o->perspective, "perspective or orthographic (default) projection");
  sub->add_option("--fov", o->fov_deg, "vertical field of view of the perspective camera (deg, default 30)")
      ->check(CLI::Range(1.0, 150.0));
  sub->add_option("--distance", o->distance_m, "camera distance from the target (m; default: fitted to the leg)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--track", o->track, "frames and video: the camera follows the hip forward (walking: the recorded hip)");
  sub->add_option("--target", o->target_m, "the point looked at, x,y,z (m; default: the leg's centre)")->delimiter(',');
  sub->add_option("--background", o->background, "background colour #rrggbb (default #ffffff)");
  sub->add_flag("--no-overlay", o->no_overlay, "no text (time, gait percent, knee angle, current)");
  sub->add_flag("--no-ghost", o->no_ghost, "no translucent reference leg");
  sub->add_flag("--no-markers", o->no_markers, "walking: no ground reaction arrow and no hip dot");
  sub->add_flag("--quiet", o->quiet, "print nothing on success");
  sub->callback([o, &action] { action = [o] { return renderCommand(*o); }; });
}

}  // namespace mrknee::cli
