// The pictures of a recording (render/picture.h): the instants, the camera,
// the strobe and the frame, drawn through viz/.
#include "render/picture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "base/errors.h"
#include "biomech/biomech.h"
#include "render/scene.h"

namespace mrknee::render {

namespace {

int cycleNumber(const Recording& rec, const PictureOptions& o) {
  const int cycles = rec.scenario.sim.cycles;
  if (o.cycle < 0 || o.cycle > cycles)
    throw InputError(fmt::format("--cycle {}: the run has cycles 1 to {}", o.cycle, cycles));
  return o.cycle == 0 ? cycles : o.cycle;
}

double cycleStart(const Recording& rec, const PictureOptions& o) {
  return (cycleNumber(rec, o) - 1) * rec.scenario.gait.cycle_s;
}

// The first cycle of a span of --strides cycles ending with --cycle.
int firstCycle(const Recording& rec, const PictureOptions& o) {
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

// Walking pictures: the ground reaction arrow's scale (README "Rendering").
constexpr double kArrowMPerBodyWeight = 0.5;
constexpr double kHipDotM = 0.015;
// The most lines a walking picture's overlay has: frameOverlay's five.
constexpr size_t kWalkOverlayLines = 5;

std::string arrowLegend(const biomech::Scenario& s) {
  return fmt::format("arrow: ground reaction on the foot, {:.1f} m = 1 body weight ({:.0f} N); dot: hip",
                     kArrowMPerBodyWeight, biomech::bodyWeight(s));
}

double singleFrameTime(const Recording& rec, const PictureOptions& o) {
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

}  // namespace

// --from-percent of the first cycle .. --to-percent of the last, within what was recorded.
Span spanOf(const Recording& rec, const PictureOptions& o, double default_from) {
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
  if (s.mode == biomech::Mode::Walk) return 0.0;
  return s.mode == biomech::Mode::Swing ? s.walk.toe_off_pct : s.gait.toe_off_pct;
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

// One camera for everything shown, fitted to it unless the options fix it.
// Tracking: fitted to the leg relative to its hip, which the target follows.
viz::Camera cameraFor(const PictureOptions& o, const Recording& rec, const std::vector<viz::Pose>& shown,
                      bool tracking) {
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
  // Walking: the overlay's lines (at most kWalkOverlayLines, frameOverlay and the
  // strobe's) get a band of their own above the drawing, which the fit then fills
  // below it: the body, the hip dot and the thigh no longer cross the text.
  if (rec.scenario.mode == biomech::Mode::Walk && !o.no_overlay) {
    const double band = double(viz::overlayHeight(o.height, kWalkOverlayLines)) / o.height;
    if (band < 0.5) {
      viz::Vec3 toward_eye, up;
      viz::viewAxes(c.view, toward_eye, up);
      const viz::Vec3 true_up = toward_eye.cross(up.cross(toward_eye).normalized());
      const double half = c.distance_m * std::tan(c.fov_deg * M_PI / 360.0), grown = half / (1 - band);
      c.target_m += (grown - half) * true_up;  // the fitted box's bottom stays at the picture's
      c.distance_m *= grown / half;
    }
  }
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

Drawing drawingOf(const PictureOptions& o, const Recording& rec) {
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
  d.walking = rec.scenario.mode == biomech::Mode::Walk, d.markers = d.walking && !o.no_markers;
  if (d.markers) {
    d.draw.grf_m_per_n = kArrowMPerBodyWeight / biomech::bodyWeight(rec.scenario);
    d.draw.grf_min_n = rec.scenario.walk.contact_threshold_n;
    d.draw.hip_marker_m = kHipDotM;
  }
  d.draw.body = d.walking;  // the trunk, pelvis, head and sound leg (viz/body.cpp)
  return d;
}

// The strobe image: o.strobe instants of the span, older ones fading.
viz::Image strobeImage(const PictureOptions& o, const Recording& rec, Drawing& d) {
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
viz::Image frameImage(const PictureOptions& o, const Recording& rec, Drawing& d, viz::Pose* drawn) {
  viz::Image image;
  const viz::Pose pose = viz::poseAt(rec.poses, singleFrameTime(rec, o));
  d.renderer->render(cameraFor(o, rec, {pose}), legAndGhost(pose, !o.no_ghost), d.draw, image);
  if (!o.no_overlay) viz::drawOverlay(image, frameOverlay(rec, pose, d.markers));
  if (drawn) *drawn = pose;
  return image;
}

std::vector<viz::Pose> sequencePoses(const std::vector<viz::Pose>& recording, double t0, double t1, double step) {
  const int n = static_cast<int>(std::floor((t1 - t0) / step + 1e-6)) + 1;
  std::vector<viz::Pose> shown;
  for (int k = 0; k < n; ++k) shown.push_back(viz::poseAt(recording, t0 + k * step));
  // The sample at a cycle's end is the next cycle's start (0 %); as the last
  // frame it ends this one. A wrap inside the span is a new cycle and stays.
  if (n > 1 && shown[n - 1].gait_percent < shown[n - 2].gait_percent) shown[n - 1].gait_percent = 100.0;
  return shown;
}

viz::Image renderStill(const PictureOptions& o, const biomech::Scenario& s, std::vector<viz::Pose> poses) {
  if (poses.empty()) throw InputError("render: the run recorded no samples");
  Recording rec{s, std::move(poses)};
  Drawing d = drawingOf(o, rec);
  placeHip(rec.scenario, rec.poses);
  return o.strobe > 0 ? strobeImage(o, rec, d) : frameImage(o, rec, d);
}

}  // namespace mrknee::render
