#include "cli/render_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "biomech/biomech.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"

namespace mrknee::cli {

using namespace io;

namespace fs = std::filesystem;

namespace {

// A scenario and its poses, from a run directory or from simulating.
struct Recording {
  biomech::Scenario scenario;
  std::string scenario_file;  // for the file:line of key errors
  std::vector<viz::Pose> poses;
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
  rec.model = biomech::describe(s);
  rec.scenario = rec.model->scenario;
  if (!rec.model->warning.empty()) std::cerr << "mrknee: warning: " << rec.model->warning << "\n";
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

// The instants to draw, as times.
struct Span {
  double t0, t1;
};

int cycleNumber(const Recording& rec, const RenderOptions& o) {
  const int cycles = rec.scenario.sim.cycles;
  if (o.cycle < 0 || o.cycle > cycles)
    throw InputError(fmt::format("--cycle {}: the run has cycles 1 to {}", o.cycle, cycles));
  return o.cycle == 0 ? cycles : o.cycle;
}

double cycleStart(const Recording& rec, const RenderOptions& o) {
  return (cycleNumber(rec, o) - 1) * rec.scenario.gait.cycle_s;
}

// The first cycle of a span of --strides cycles ending with --cycle.
int firstCycle(const Recording& rec, const RenderOptions& o) {
  const int last = cycleNumber(rec, o);
  if (o.strides > last)
    throw InputError(fmt::format("--strides {}: only {} cycles up to cycle {}", o.strides, last, last));
  return last - o.strides + 1;
}

// What a recording covers, for messages about instants it does not have.
std::string recordedRange(const Recording& rec) {
  const double T = rec.scenario.gait.cycle_s, t0 = rec.poses.front().time_s;
  const double period = rec.poses.size() > 1 ? rec.poses[1].time_s - t0 : 0;
  const double t1 = rec.poses.back().time_s + period;
  const int complete = T > 0 ? static_cast<int>(std::floor(t1 / T + 1e-6)) : 0;
  std::string cycles = complete > 0 ? fmt::format("cycles 1 to {} of {:.3f} s", complete, T)
                                    : fmt::format("no whole cycle of {:.3f} s", T);
  return fmt::format("the recording has t = {:.3f} to {:.3f} s: {} (of the {} the scenario asked for)", t0, t1, cycles,
                     rec.scenario.sim.cycles);
}

// --from-percent of the first cycle .. --to-percent of the last, within what was recorded.
Span spanOf(const Recording& rec, const RenderOptions& o, double default_from) {
  const double from = o.from_percent >= 0 ? o.from_percent : default_from, to = o.to_percent >= 0 ? o.to_percent : 100;
  if (o.strides == 1 && !(from < to))
    throw InputError(fmt::format("--from-percent {} must be below --to-percent {}", from, to));
  const double start = cycleStart(rec, o), T = rec.scenario.gait.cycle_s;
  const double first = (firstCycle(rec, o) - 1) * T;
  Span s{first + from / 100 * T, start + to / 100 * T};
  // The recording ends just before the sample at its end time (biomech/run.cpp),
  // whose pose viz::poseAt holds from the last sample.
  const double period = rec.poses.size() > 1 ? rec.poses[1].time_s - rec.poses[0].time_s : 0;
  s.t0 = std::max(s.t0, rec.poses.front().time_s);
  s.t1 = std::min(s.t1, rec.poses.back().time_s + period);
  // Swing replays record each swing from the first controller sample at or
  // after toe-off: a start between two recorded swings moves on to that sample.
  const auto next = std::lower_bound(rec.poses.begin(), rec.poses.end(), s.t0,
                                     [](const viz::Pose& p, double t) { return p.time_s < t; });
  if (next != rec.poses.begin() && next != rec.poses.end() && next->time_s - (next - 1)->time_s > 3 * period)
    s.t0 = next->time_s;
  if (!(s.t0 < s.t1))
    throw InputError(fmt::format("{} to {} % of cycle {}: not in the recording; {}", from, to, cycleNumber(rec, o),
                                 recordedRange(rec)));
  return s;
}

// Where a strobe starts by default: the bench's and the swing replays' toe-off
// (a strobe of the swing); whole-cycle walking, the stride's start.
double strobeStartPercent(const biomech::Scenario& s) {
  if (s.mode == "walk") return 0.0;
  return s.mode == "swing" ? s.walk.toe_off_pct : s.gait.toe_off_pct;
}

// Walking pictures: the ground reaction arrow's scale (README "Rendering").
constexpr double kArrowMPerBodyWeight = 0.5;
constexpr double kHipDotM = 0.015;

std::string arrowLegend(const biomech::Scenario& s) {
  return fmt::format("arrow: ground reaction on the foot, {:.1f} m = 1 body weight ({:.0f} N); dot: hip",
                     kArrowMPerBodyWeight, biomech::bodyWeight(s));
}

// The overlay of a frame; walking adds the ground reaction and the legend.
std::vector<std::string> frameOverlay(const Recording& rec, const viz::Pose& p, bool markers) {
  std::vector<std::string> lines = viz::poseOverlay(p);
  if (!p.walking) return lines;
  const double bw = biomech::bodyWeight(rec.scenario);
  lines.push_back(fmt::format("ground reaction {:.0f}, {:.0f} N ({:.2f} body weight)   hip {:.3f}, {:.3f} m", p.grf_n.x(),
                              p.grf_n.y(), p.grf_n.y() / bw, p.hip_m.x(), p.hip_m.y()));
  if (markers) lines.push_back(arrowLegend(rec.scenario));
  return lines;
}

double singleFrameTime(const Recording& rec, const RenderOptions& o) {
  if (o.at_time_s >= 0) return o.at_time_s;
  const double start = cycleStart(rec, o), T = rec.scenario.gait.cycle_s;
  if (o.at_percent >= 0) return start + o.at_percent / 100 * T;
  // Neither: the peak knee flexion of the cycle, the picture a paper shows.
  const viz::Pose* best = nullptr;
  for (const auto& p : rec.poses)
    if (p.time_s >= start && p.time_s < start + T && (!best || p.knee_rad > best->knee_rad)) best = &p;
  if (!best)
    throw InputError(fmt::format("cycle {} is not in the recording; {}", cycleNumber(rec, o), recordedRange(rec)));
  return best->time_s;
}

// One camera for everything shown, fitted to it unless the options fix it.
// Tracking: fitted to the leg relative to its hip, which the target follows.
viz::Camera cameraFor(const RenderOptions& o, const Recording& rec, const std::vector<viz::Pose>& shown,
                      bool tracking = false) {
  viz::Camera c;
  c.view = o.view;
  c.orthographic = !o.perspective;
  c.fov_deg = o.fov_deg;
  std::vector<viz::Vec3> points;
  viz::LegDims dims = sceneOf(rec.scenario).dims;
  for (const auto& p : shown) {
    const viz::Vec3 origin = tracking ? viz::Vec3(p.hip_m.x(), 0, 0) : viz::Vec3::Zero();
    for (const auto& e : viz::poseExtent(dims, p)) points.push_back(e - origin);
  }
  c = viz::fitCamera(c, points, double(o.width) / o.height);
  if (o.distance_m > 0) c.distance_m = o.distance_m;
  if (!o.target_m.empty()) c.target_m = viz::Vec3(o.target_m[0], o.target_m[1], o.target_m[2]);
  return c;
}

std::vector<viz::LegInstance> legAndGhost(const viz::Pose& p, bool ghost) {
  std::vector<viz::LegInstance> legs{viz::LegInstance{p}};
  // 5 mm behind the leg: hidden where it coincides, seen where tracking errs.
  if (ghost) legs.push_back(viz::LegInstance{p, 0.35f, 0.005, true});
  return legs;
}

void writePng(const std::string& path, const viz::Image& image) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  writeFileAtomically(path, viz::encodePng(image));
}

// What every picture of a recording needs: the renderer of its scene and how to draw it.
struct Drawing {
  std::unique_ptr<viz::Renderer> renderer;
  viz::DrawOptions draw;
  bool walking = false, markers = false;
};

Drawing drawingOf(const RenderOptions& o, const Recording& rec) {
  const viz::SceneDesc scene = sceneOf(rec.scenario);
  Drawing d;
  d.draw.background = viz::parseColor(o.background);
  // Translate a bad mesh into its key, so that the message names the file's line.
  try {
    d.renderer = std::make_unique<viz::Renderer>(scene, o.width, o.height, o.samples);
  } catch (const viz::BadInput& e) {
    const std::string what = e.what();
    for (viz::Part p : viz::kAllParts) {
      const std::string& file = scene.meshes[static_cast<int>(p)].file;
      if (!file.empty() && what.rfind(file + ":", 0) == 0)
        throw InputError("key render." + std::string(viz::partName(p)) + ".file: " + what);
    }
    throw;
  }
  d.walking = rec.scenario.mode == "walk", d.markers = d.walking && !o.no_markers;
  if (d.markers) {
    d.draw.grf_m_per_n = kArrowMPerBodyWeight / biomech::bodyWeight(rec.scenario);
    d.draw.grf_min_n = rec.scenario.walk.contact_threshold_n;
    d.draw.hip_marker_m = kHipDotM;
  }
  return d;
}

// The strobe image: o.strobe instants of the span, older ones fading.
viz::Image strobeImage(const RenderOptions& o, const Recording& rec, Drawing& d) {
  viz::Image image;
  const bool walking = d.walking;
  const Span span = spanOf(rec, o, strobeStartPercent(rec.scenario));
  std::vector<viz::Pose> shown;
  for (int k = 0; k < o.strobe; ++k)
    shown.push_back(viz::poseAt(rec.poses, o.strobe == 1 ? span.t1 : span.t0 + (span.t1 - span.t0) * k / (o.strobe - 1)));
  // Gait percent of the cycle drawn (the recorded column wraps to 0 at 100 %).
  const double T = rec.scenario.gait.cycle_s;
  const int first = firstCycle(rec, o), last = cycleNumber(rec, o);
  auto percentOf = [&](double t, int cycle) { return 100 * (t - (cycle - 1) * T) / T; };
  std::vector<viz::LegInstance> legs;
  for (int k = 0; k < o.strobe; ++k) {
    // Older instants fade and sit further back (2 mm each), the last one opaque in front.
    // Walking spreads them along the path, where they overlap less: they fade less.
    const double age = o.strobe == 1 ? 0.0 : double(o.strobe - 1 - k) / (o.strobe - 1);
    legs.push_back({shown[k], static_cast<float>(1.0 - (walking ? 0.6 : 0.8) * age), 0.002 * (o.strobe - 1 - k), false});
  }
  d.renderer->render(cameraFor(o, rec, shown), legs, d.draw, image);
  double peak = 0;
  for (const auto& p : shown) peak = std::max(peak, p.knee_rad * 180 / M_PI);
  std::vector<std::string> lines{
      first == last ? fmt::format("{} instants, {:.2f} to {:.2f} s ({:.0f} to {:.0f} % of cycle {})", o.strobe, span.t0,
                                  span.t1, percentOf(span.t0, last), percentOf(span.t1, last), last)
                    : fmt::format("{} instants, {:.2f} to {:.2f} s ({:.0f} % of cycle {} to {:.0f} % of cycle {})",
                                  o.strobe, span.t0, span.t1, percentOf(span.t0, first), first,
                                  percentOf(span.t1, last), last),
      fmt::format(walking ? "peak knee {:.1f} deg of the instants shown" : "peak knee {:.1f} deg in the swing", peak)};
  if (walking)
    lines.push_back(fmt::format("hip from {:.2f} to {:.2f} m", shown.front().hip_m.x(), shown.back().hip_m.x()));
  if (d.markers) lines.push_back(arrowLegend(rec.scenario));
  if (!o.no_overlay) viz::drawOverlay(image, lines);
  return image;
}

// One frame: at --at-time, --at-percent, or the cycle's peak knee flexion.
viz::Image frameImage(const RenderOptions& o, const Recording& rec, Drawing& d, viz::Pose* drawn = nullptr) {
  viz::Image image;
  const viz::Pose pose = viz::poseAt(rec.poses, singleFrameTime(rec, o));
  d.renderer->render(cameraFor(o, rec, {pose}), legAndGhost(pose, !o.no_ghost), d.draw, image);
  if (!o.no_overlay) viz::drawOverlay(image, frameOverlay(rec, pose, d.markers));
  if (drawn) *drawn = pose;
  return image;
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
    const Span span = spanOf(rec, o, rec.scenario.mode == "swing" ? strobeStartPercent(rec.scenario) : 0.0);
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

std::vector<viz::Pose> sequencePoses(const std::vector<viz::Pose>& recording, double t0, double t1, double step) {
  const int n = static_cast<int>(std::floor((t1 - t0) / step + 1e-6)) + 1;
  std::vector<viz::Pose> shown;
  for (int k = 0; k < n; ++k) shown.push_back(viz::poseAt(recording, t0 + k * step));
  // The sample at a cycle's end is the next cycle's start (0 %); as the last
  // frame it ends this one. A wrap inside the span is a new cycle and stays.
  if (n > 1 && shown[n - 1].gait_percent < shown[n - 2].gait_percent) shown[n - 1].gait_percent = 100.0;
  return shown;
}

viz::Image renderStill(const RenderOptions& o, const biomech::Scenario& s, std::vector<viz::Pose> poses) {
  if (poses.empty()) throw InputError("render: the run recorded no samples");
  Recording rec{s, "", std::move(poses), ""};
  Drawing d = drawingOf(o, rec);
  placeHip(rec.scenario, rec.poses);
  return o.strobe > 0 ? strobeImage(o, rec, d) : frameImage(o, rec, d);
}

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
