// The library API's pictures as files (api/pictures.h): `mrknee render`'s
// recording (a run directory, or a scenario simulated first), and its frame,
// strobe, sequence and video drawn through render/ and written.
#include "api/pictures.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "base/errors.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"
#include "render/scene.h"

namespace mrknee::api {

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

Recording fromRunDir(const PicturesRequest& o) {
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

Recording fromScenario(const PicturesRequest& o, const std::function<void(const std::string&)>& warn) {
  Recording rec;
  rec.scenario_file = o.scenario_file;
  biomech::Scenario s = o.scenario_file.empty() ? biomech::Scenario{} : loadScenario(o.scenario_file);
  for (const auto& set : o.sets) applySet(s, set);
  // Checked as simulate checks it (the stroke against the gait among it).
  const api::PreparedScenario p = prepareScenario(s, o.scenario_file);
  rec.model = p.model;
  rec.scenario = p.scenario;
  for (const auto& w : p.warnings) warn(w);
  rec.default_out = "render.png";
  return rec;  // simulated once the scene is known to be drawable
}

// The run is kept as simulate would keep it (runs/<name>), so that nothing
// computed is lost and the picture can be redrawn later with --run.
void simulateFirst(Recording& rec, const std::function<void(const std::string&)>& say) {
  const std::string start = utcNow();
  const biomech::RunResult r = rec.model ? biomech::run(rec.model) : biomech::run(rec.scenario);
  const std::string dir = freshRunDirectory("runs/" + rec.scenario.name);
  writeRunDirectory(dir, rec.scenario, r, start);
  if (!r.complete) throw SimulationError("simulation failed " + r.failure + " (the run up to there is in " + dir + ")");
  say("simulated: " + dir + " (redraw with --run " + dir + ")");
  rec.poses = posesOf(r);
}

void writePng(const std::string& path, const viz::Image& image) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  writeFileAtomically(path, viz::encodePng(image));
}

void draw(const PicturesRequest& o, Recording& rec, const std::function<void(const std::string&)>& say) {
  Drawing d = drawingOf(o, rec);
  if (rec.poses.empty()) simulateFirst(rec, say);
  placeHip(rec.scenario, rec.poses, rec.model ? &rec.model->gait : nullptr);
  const bool markers = d.markers;
  viz::Image image;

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
}

}  // namespace

void drawPictures(const PicturesRequest& o, const std::function<void(const std::string&)>& say,
                  const std::function<void(const std::string&)>& warn) {
  Recording rec = o.run_dir.empty() ? fromScenario(o, warn) : fromRunDir(o);
  draw(o, rec, say);
}

}  // namespace mrknee::api
