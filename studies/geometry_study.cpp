// The geometry comparison: the variants over their gait, as CSV files and plots.
#include "studies/geometry_study.h"

#include <fmt/format.h>

#include <filesystem>

#include "actuators/damper_law.h"
#include "base/errors.h"
#include "geometry/variants.h"
#include "io/outputs.h"
#include "io/plot.h"

namespace fs = std::filesystem;

namespace mrknee::studies {

// The files and figures are written by io/ (io/outputs.h, io/plot.h).
using namespace geometry;
using namespace io;

VariantReport analyzeScenarioVariant(const io::GeometryVariant& v, std::string* warning_out) {
  const biomech::Scenario& s = v.scenario;
  std::string warning;
  const biomech::ResolvedGait gait = biomech::resolveGait(s, &warning);
  if (!warning.empty() && warning_out) *warning_out = "variant " + v.name + ": " + warning;
  const gaits::FourierSeries& knee = gait.curves.knee_deg;
  // The scenario's damper law (damper.model) and force scale, through the one
  // force function of every law (actuators::damperForce, as api::damperForces
  // and the Simbody element use it); before issue 24 this was the sigmoid alone.
  if (s.damper.model == actuators::DamperModel::BoucWen)
    throw InputError("variant " + v.name + ": key damper.model: bouc-wen has memory, so its braking torque at a "
                     "point of the gait is not defined; the geometry comparison takes sigmoid or bingham");
  const actuators::DamperParams damper = biomech::scaledDamper(s);
  GaitContext g{[&knee](double p) {
                  const auto e = knee.eval(p);
                  return KneeAtPhase{e.value, e.d1};
                },
                gait.cycle_s,
                [damper](double i, double x, double vel) { return actuators::damperForce(damper, i, x, vel); }};
  const VariantSpec spec{v.name, s.linkage, s.damper.length_min_m, s.damper.length_max_m,
                                   s.damper.ref_length_m, s.damper.i_max_a};
  return analyzeVariant(spec, g);
}

namespace {
std::string toggleText(const VariantReport& r) {
  return r.toggle_deg ? fmt::format("{:.1f}", *r.toggle_deg) : "";
}

}  // namespace

std::string geometrySummaryCsv(const std::vector<VariantReport>& rs) {
  std::string out =
      "name,length_min_mm,length_max_mm,stroke_needed_mm,stroke_available_mm,fits,moment_arm_10deg_mm,"
      "moment_arm_30deg_mm,moment_arm_60deg_mm,max_braking_torque_0A_Nm,max_braking_torque_imax_Nm,toggle_deg\n";
  for (const auto& r : rs)
    out += fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{}\n", r.name,
                       r.length_min_m * 1e3, r.length_max_m * 1e3, r.stroke_needed_m * 1e3,
                       r.stroke_available_m * 1e3, r.fits ? "yes" : "no", r.arm_10_m * 1e3, r.arm_30_m * 1e3,
                       r.arm_60_m * 1e3, r.max_braking0_nm, r.max_braking_imax_nm, toggleText(r));
  return out;
}

// Long format: one row per point of one curve of one variant.
std::string geometryCurvesCsv(const std::vector<VariantReport>& rs) {
  std::string out = "variant,x_name,x,y_name,y\n";
  auto row = [&out](const std::string& v, const char* xn, double x, const char* yn, double y) {
    out += fmt::format("{},{},{:.9g},{},{:.9g}\n", v, xn, x, yn, y);
  };
  for (const auto& r : rs) {
    for (const auto& c : r.cycle) {
      row(r.name, "gait_pct", c.gait_pct, "knee_deg", c.knee_deg);
      row(r.name, "gait_pct", c.gait_pct, "damper_length_mm", c.length_m * 1e3);
      row(r.name, "gait_pct", c.gait_pct, "moment_arm_mm", c.moment_arm_m * 1e3);
      row(r.name, "gait_pct", c.gait_pct, "damper_rate_mm_s", c.rate_m_s * 1e3);
      row(r.name, "gait_pct", c.gait_pct, "braking_torque_0A_Nm", c.braking0_nm);
      row(r.name, "gait_pct", c.gait_pct, "braking_torque_imax_Nm", c.braking_imax_nm);
      row(r.name, "knee_deg", c.knee_deg, "braking_torque_0A_Nm", c.braking0_nm);
      row(r.name, "knee_deg", c.knee_deg, "braking_torque_imax_Nm", c.braking_imax_nm);
    }
    for (const auto& a : r.arm) {
      row(r.name, "knee_deg", a.knee_deg, "moment_arm_mm", a.moment_arm_m * 1e3);
      row(r.name, "knee_deg", a.knee_deg, "damper_length_mm", a.length_m * 1e3);
    }
  }
  return out;
}

namespace {
void plots(const std::vector<VariantReport>& rs, const fs::path& dir) {
  PlotSpec arm{"Moment arm of the damper about the knee", "knee flexion (deg)", "moment arm (mm)", {}};
  PlotSpec len{"Damper length over the gait cycle", "gait cycle (%)", "damper length (mm)", {}};
  PlotSpec brk{"Braking torque at the gait's damper velocities (solid: at the current limit, dashed: at 0 A)",
               "gait cycle (%)", "braking torque (N m, + opposes the knee's motion)", {}};
  // The same against knee angle (the view): each curve loops, flexing then extending.
  PlotSpec brk_knee{"Braking torque against knee angle, at the gait's damper velocities (solid: current limit, dashed: 0 A)",
                    "knee flexion (deg)", "braking torque (N m, + opposes the knee's motion)", {}};
  // Why the torque dips below zero (geometry/variants.cpp, actuators/sigmoid.cpp): the law's
  // force changes sign where v + k x = 0 and carries the offset f0, not where the velocity does.
  const std::string why_negative =
      "Negative dips at the knee's velocity reversals are the damper law, not a fault: its force changes sign where\n"
      "v + k x = 0 (the hysteresis shift k x) and carries the offset f0, so just after a reversal the damper still\n"
      "pushes the old way and briefly assists the motion instead of braking it.";
  brk.caption = brk_knee.caption = why_negative;
  brk.height = brk_knee.height = 680;
  brk.style = brk_knee.style = PlotStyle::Lines;
  arm.style = len.style = PlotStyle::Lines;
  for (size_t v = 0; v < rs.size(); ++v) {
    const auto& r = rs[v];
    // One colour per variant (past the palette, another dash pattern), the current by solid or dashed.
    const size_t n = plotPalette().size();
    const int color = static_cast<int>(v % n), base_dash = static_cast<int>(v / n) * 2;
    PlotSeries a{r.name, {}, {}, color, base_dash + 1}, l{r.name, {}, {}, color, base_dash + 1};
    PlotSeries b0{r.name + " 0 A", {}, {}, color, base_dash + 2}, bi{r.name + " Imax", {}, {}, color, base_dash + 1};
    PlotSeries k0 = b0, ki = bi;
    for (const auto& p : r.arm) {
      a.x.push_back(p.knee_deg);
      a.y.push_back(p.moment_arm_m * 1e3);
    }
    for (const auto& c : r.cycle) {
      l.x.push_back(c.gait_pct);
      l.y.push_back(c.length_m * 1e3);
      b0.x.push_back(c.gait_pct);
      b0.y.push_back(c.braking0_nm);
      bi.x.push_back(c.gait_pct);
      bi.y.push_back(c.braking_imax_nm);
      k0.x.push_back(c.knee_deg);
      k0.y.push_back(c.braking0_nm);
      ki.x.push_back(c.knee_deg);
      ki.y.push_back(c.braking_imax_nm);
    }
    brk_knee.series.push_back(ki);
    brk_knee.series.push_back(k0);
    arm.series.push_back(a);
    len.series.push_back(l);
    brk.series.push_back(bi);
    brk.series.push_back(b0);
  }
  plotLines(arm, (dir / "moment_arm").string());
  plotLines(len, (dir / "damper_length").string());
  plotLines(brk, (dir / "braking_torque").string());
  plotLines(brk_knee, (dir / "braking_torque_vs_knee").string());
}
}  // namespace

std::vector<std::string> writeGeometryStudy(const std::string& out_dir, const VariantsFile& f,
                                            const std::vector<VariantReport>& reports, bool* plotted) {
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  writeFileAtomically((dir / "geometry.csv").string(), geometrySummaryCsv(reports));
  writeFileAtomically((dir / "curves.csv").string(), geometryCurvesCsv(reports));
  writeFileAtomically((dir / "variants_sweep.yaml").string(), variantsAsSweepList(f));
  std::vector<std::string> warnings;
  if (plotted) *plotted = true;
  try {
    plots(reports, dir);
  } catch (const PlotError& e) {
    warnings.push_back(e.what());
    if (plotted) *plotted = false;
  }
  return warnings;
}

}  // namespace mrknee::studies
