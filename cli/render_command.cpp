#include "cli/render_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "api/mrknee.h"
#include "biomech/biomech.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"
#include "render/picture.h"
#include "render/scene.h"

namespace mrknee::cli {

using namespace io;
using namespace render;

namespace fs = std::filesystem;

namespace {

// A scenario and its poses, from a run directory or from simulating.
struct Recording : render::Recording {
  std::string scenario_file;  // for the file:line of key errors
  std::string default_out;    // where a frame goes without --out
  std::shared_ptr<const biomech::ModelDescription> model = nullptr;  // resolved once (a simulated scene; null for --run)
};

Recording fromRunDir(const RenderOptions& o) {
  if (!fs::is_directory(o.run_dir)) throw InputError("--run " + o.run_dir + ": no such run directory");
  Recording rec;
  rec.scenario_file = (fs::path(o.run_dir) / "scenario.yaml").string();
  const std::string csv = (fs::path(o.run_dir) / "timeseries.csv").string();
  for (const auto& f : {rec.scenario_file, csv})
    if (!fs::is_regular_file(f)) throw InputError("--run " + o.run_dir + ": " + f + " is missing (not a run directory?)");
  rec.scenario = loadScenario(rec.scenario_file);
  for (const auto& set : o.sets) {
    // A recording cannot show other physics; only how it is drawn may change.
    if (set.rfind("render.", 0) != 0)
      throw InputError("--set " + set + ": a recorded run takes render.* keys only (simulate again to change the rest)");
    applySet(rec.scenario, set);
  }
  rec.poses = viz::readTimeseries(csv);
  rec.default_out = (fs::path(o.run_dir) / "render.png").string();
  return rec;
}

Recording fromScenario(const RenderOptions& o) {
  Recording rec;
  rec.scenario_file = o.scenario_file;
  biomech::Scenario s = o.scenario_file.empty() ? biomech::Scenario{} : loadScenario(o.scenario_file);
  for (const auto& set : o.sets) applySet(s, set);
  // Checked as simulate checks it (the stroke against the gait among it).
  const api::PreparedScenario p = api::prepareScenario(s, o.scenario_file);
  rec.model = p.model;
  rec.scenario = p.scenario;
  for (const auto& w : p.warnings) std::cerr << "mrknee: warning: " << w << "\n";
  rec.default_out = "render.png";
  return rec;  // simulated once the scene is known to be drawable
}

// The run is kept as simulate would keep it (runs/<name>), so that nothing
// computed is lost and the picture can be redrawn later with --run.
void simulate(Recording& rec, bool quiet) {
  const std::string start = utcNow();
  const biomech::RunResult r = rec.model ? biomech::run(rec.model) : biomech::run(rec.scenario);
  const std::string dir = freshRunDirectory("runs/" + rec.scenario.name);
  writeRunDirectory(dir, rec.scenario, r, start);
  if (!r.complete) throw SimulationError("simulation failed " + r.failure + " (the run up to there is in " + dir + ")");
  if (!quiet) std::cout << "simulated: " << dir << " (redraw with --run " << dir << ")\n";
  rec.poses = posesOf(r);
}

void writePng(const std::string& path, const viz::Image& image) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  writeFileAtomically(path, viz::encodePng(image));
}

int draw(const RenderOptions& o, Recording& rec) {
  Drawing d = drawingOf(o, rec);
  if (rec.poses.empty()) simulate(rec, o.quiet);
  placeHip(rec.scenario, rec.poses, rec.model ? &rec.model->gait : nullptr);
  const bool markers = d.markers;
  viz::Image image;
  auto say = [&](const std::string& what) {
    if (!o.quiet) std::cout << what << "\n";
  };

  const bool sequence = !o.frames_dir.empty() || !o.video_file.empty();
  if (o.strobe > 0) {
    const std::string out = o.out_file.empty() ? rec.default_out : o.out_file;
    writePng(out, strobeImage(o, rec, d));
    say("wrote " + out);
  }
  if (sequence) {
    // Swing replays record the swing only: the default span starts there.
    const Span span = spanOf(rec, o, rec.scenario.mode == biomech::Mode::Swing ? strobeStartPercent(rec.scenario) : 0.0);
    const double step = 1.0 / (o.fps * o.slowdown);
    const std::vector<viz::Pose> shown = sequencePoses(rec.poses, span.t0, span.t1, step);
    const int n = static_cast<int>(shown.size());
    const viz::Camera camera = cameraFor(o, rec, shown, o.track);  // one camera for the whole sequence
    std::unique_ptr<viz::VideoWriter> video;
    if (!o.video_file.empty()) video = std::make_unique<viz::VideoWriter>(o.video_file, o.width, o.height, o.fps);
    if (!o.frames_dir.empty()) fs::create_directories(o.frames_dir);
    for (int k = 0; k < n; ++k) {
      viz::Camera at = camera;
      if (o.track) at.target_m.x() += shown[k].hip_m.x();
      d.renderer->render(at, legAndGhost(shown[k], !o.no_ghost), d.draw, image);
      if (!o.no_overlay) viz::drawOverlay(image, frameOverlay(rec, shown[k], markers));
      if (video) video->add(image);
      if (!o.frames_dir.empty()) writePng((fs::path(o.frames_dir) / fmt::format("frame_{:05d}.png", k)).string(), image);
    }
    if (video) {
      video->finish();
      say(fmt::format("wrote {} ({} frames at {} fps)", o.video_file, n, o.fps));
    }
    if (!o.frames_dir.empty()) say(fmt::format("wrote {} frames to {}", n, o.frames_dir));
  }
  if (o.strobe == 0 && (!sequence || o.at_percent >= 0 || o.at_time_s >= 0)) {
    viz::Pose pose;
    const std::string out = o.out_file.empty() ? rec.default_out : o.out_file;
    writePng(out, frameImage(o, rec, d, &pose));
    say(fmt::format("wrote {} (t = {:.3f} s, {:.1f} % of the cycle)", out, pose.time_s, pose.gait_percent));
  }
  return 0;
}

}  // namespace

int renderCommand(const RenderOptions& o) {
  std::string origin = o.scenario_file;
  try {
    if (!o.run_dir.empty() && !o.scenario_file.empty()) throw InputError("give a scenario or --run DIR, not both");
    if (o.target_m.size() != 0 && o.target_m.size() != 3) throw InputError("--target: expected x,y,z in metres");
    if (o.at_percent >= 0 && o.at_time_s >= 0) throw InputError("give --at-percent or --at-time, not both");
    if (o.strobe > 0 && (!o.frames_dir.empty() || !o.video_file.empty()))
      throw InputError("--strobe makes one picture: run --frames or --video separately");
    if (!o.run_dir.empty()) origin = (fs::path(o.run_dir) / "scenario.yaml").string();
    Recording rec = o.run_dir.empty() ? fromScenario(o) : fromRunDir(o);
    return draw(o, rec);
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << locateKeyError(origin, e.what()) << "\n";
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
