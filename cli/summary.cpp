#include "cli/summary.h"

#include <fmt/format.h>

#include "api/keys.h"
#include "api/mrknee.h"

#include <cmath>

namespace mrknee::cli {

namespace {
// The labels' column, as wide as the longest label (the walk's "compensation (sound leg + regulator, J)"),
// and the values', as the longest value ("+146.9/-158.0", "6.25 +/- 0.00" and one more): a longer one
// would push what follows out of its column.
constexpr int kLabelWidth = 40, kValueWidth = 14;

// The peak flexion of the gait the run followed (not always the default's
// Camargo normal), over 1000 points of its cycle.
std::string referencePeak(const biomech::Scenario& s, const biomech::RunResult& r) {
  gaits::GaitCurves resolved;  // only for a result without its description
  const gaits::GaitCurves& g = r.model ? r.model->gait : (resolved = api::scenarioGait(s).curves);
  double peak = -INFINITY, at = 0;
  for (int i = 0; i < 1000; ++i)
    if (const double k = g.knee_deg.value(i / 1000.0); k > peak) peak = k, at = i / 10.0;
  return fmt::format("reference gait: {} {:.1f} @ {:.0f} %", g.name, peak, at);
}

// Each knee event of a walk, one a line (at most `most`, then how many more).
std::string failureLines(const biomech::WalkSummary& g, size_t most) {
  std::string out;
  if (g.failures.empty()) return out;
  out += fmt::format("  knee causes of falls, trips and buckling ({}; every stride, warm-up too):\n", g.failures.size());
  for (size_t i = 0; i < g.failures.size() && i < most; ++i)
    out += "    " + api::describeFailure(g.failures[i]) + "\n";
  if (g.failures.size() > most) out += fmt::format("    ... and {} more (metrics.json: failures)\n", g.failures.size() - most);
  return out;
}
}  // namespace

std::string walkFailureSummary(const biomech::Scenario& s, const biomech::RunResult& r) {
  if (!r.gait) return "";
  const biomech::WalkSummary& g = *r.gait;
  std::string out = fmt::format("{} | walk stopped: strides completed {}, evaluated {} | {} at {:g} Hz\n", s.name,
                                g.strides_completed, g.strides.size(), s.controller.type, s.controller.rate_hz);
  if (const biomech::FailureEvent* f = g.fall()) out += "  " + api::describeFailure(*f) + "\n";
  if (!g.strides.empty())
    out += fmt::format("  over the {} evaluated strides: swing RMS error {:.2f} deg, trips / buckling {} / {}\n",
                       g.strides.size(), g.mean.swing_rms_error_deg, g.mean.trips, g.mean.buckling_events);
  return out + failureLines(g, 12);
}

std::string summaryTable(const biomech::Scenario& s, const biomech::RunResult& r) {
  const auto& m = r.metrics;
  std::string out = fmt::format("{} | {} cycles, metrics over the last {} ({:.2f} to {:.2f} s) | {} at {:g} Hz\n",
                                s.name, s.sim.cycles, s.sim.eval_cycles, m.eval_start_s, m.eval_end_s,
                                s.controller.type, s.controller.rate_hz);
  auto row = [&out](const std::string& what, const std::string& ours, const std::string& seed) {
    out += fmt::format("  {:<{}} {:>{}}   {}\n", what, kLabelWidth, ours, kValueWidth, seed);
  };
  row("metric", "mrknee", "seed (Zuo et al. 2021)");
  row("max positive knee error (deg)", fmt::format("{:+.2f}", m.max_pos_error_deg), "+9.4 at 62 % (Fig. 21)");
  row("max negative knee error (deg)", fmt::format("{:+.2f}", m.max_neg_error_deg), "-4.7 at 14 % (Fig. 21)");
  row("error at 77 % (deg)", fmt::format("{:+.2f}", m.error_at_77pct_deg), "-3.8 (Fig. 21)");
  row("RMS knee error (deg)", fmt::format("{:.2f}", m.rms_error_deg), "-");
  row("swing: max +/- error (deg)", fmt::format("{:+.2f}/{:+.2f}", m.swing_max_pos_error_deg, m.swing_max_neg_error_deg),
      "+9.4 at 62 % / -3.8 at 77 %");
  row("swing: RMS error (deg)", fmt::format("{:.2f}", m.swing_rms_error_deg), "-");
  row("peak knee flexion (deg @ %)", fmt::format("{:.1f} @ {:.0f}", m.peak_knee_flexion_deg, m.peak_knee_flexion_pct),
      referencePeak(s, r));
  row("damper length min (mm)", fmt::format("{:.1f}", m.damper_length_min_mm),
      "193.7 at 100 % (psi0 = 0 allows no less than 195)");
  row("damper length max (mm)", fmt::format("{:.1f}", m.damper_length_max_mm), "227 at 72 %");
  row("peak damper force (N)", fmt::format("{:.1f}", m.peak_damper_force_n), "-");
  row("electrical energy per cycle (J)", fmt::format("{:.3f}", m.electrical_energy_per_cycle_j), "-");
  row("saturated fraction", fmt::format("{:.3f}", m.saturated_fraction), "-");
  row("stroke limit events", fmt::format("{}", r.stroke_events.size()), "-");
  auto test = [&s](double i) {
    const auto e = api::damperTestExtremes(s.damper, i, 15, 1);
    return fmt::format("{:+.1f}/{:+.1f}", e.max_n, e.min_n);
  };
  row("damper test 15 mm, 1 Hz, 0 A (N)", test(0.0),
      s.damper.model == actuators::DamperModel::Sigmoid ? "22.4 (Fig. 9; the model cannot match it, MODEL.md)"
                                                        : "22.4 (Fig. 9)");
  row("damper test 15 mm, 1 Hz, 2 A (N)", test(2.0), "147.7 (Fig. 9)");
  if (r.walk) {
    const auto& w = *r.walk;
    // Winter 1992 (Phys Ther 72:45): minimum toe clearance 1.29 +/- 0.45 cm in healthy gait.
    row("min toe clearance (mm @ %)", fmt::format("{:.1f} @ {:.0f}", w.min_toe_clearance_mm, w.min_toe_clearance_pct),
        "healthy gait 12.9 +/- 4.5 (Winter 1992)");
    row("trips", fmt::format("{}", w.trips.size()), "-");
    row("heel strike knee velocity (deg/s)", w.heel_struck ? fmt::format("{:.0f}", w.heel_strike_knee_velocity_deg_s) : "none",
        "-");
    row("peak contact force at heel strike (N)", fmt::format("{:.0f}", w.peak_contact_force_n), "-");
  }
  if (r.gait) {
    const biomech::WalkSummary& g = *r.gait;
    const biomech::StrideMetrics &m = g.mean, &sd = g.sd;
    auto pm = [](double a, double b, const char* f) { return fmt::format(fmt::runtime(f), a, b); };
    out += fmt::format("  walking, {} strides evaluated (mean +/- SD over strides)\n", g.strides.size());
    // Healthy references: shared/data/grf (Camargo 2021) and GAIT_RIG.md.
    row("swing RMS error (deg)", pm(m.swing_rms_error_deg, sd.swing_rms_error_deg, "{:.2f} +/- {:.2f}"), "-");
    row("stance duration (% of stride)", pm(m.stance_pct, sd.stance_pct, "{:.1f} +/- {:.1f}"), "healthy 59 (Camargo)");
    row("stance peak flexion (deg @ %)", pm(m.stance_peak_flexion_deg, m.stance_peak_flexion_pct, "{:.1f} @ {:.0f}"),
        "healthy 15-20; MPKs less");
    row("1st vertical GRF peak (BW @ %)", pm(m.grf_first_peak_bw, m.grf_first_peak_pct, "{:.2f} @ {:.0f}"),
        "1.04 @ 11 (Camargo normal)");
    double max_grf = 0, slip = 0, clear = INFINITY;
    for (const auto& s : g.strides) {
      max_grf = std::max(max_grf, s.grf_vertical_max_bw);
      slip = std::max(slip, s.foot_slip_mm);
      clear = std::min(clear, s.min_toe_clearance_mm);
    }
    row("largest vertical GRF (BW)", fmt::format("{:.2f}", max_grf), "-");
    row("heel strike impact (BW, first 50 ms)", fmt::format("{:.2f}", m.heel_strike_impact_bw), "-");
    row("min toe clearance (mm)", fmt::format("{:.1f}", clear), "healthy 12.9 +/- 4.5 (Winter 1992)");
    row("trips / buckling / falls", fmt::format("{} / {} / {}", m.trips, m.buckling_events, g.falls), "-");
    row("GRF RMS from measured: vert / AP (BW)",
        pm(m.grf_vertical_rms_bw, m.grf_fore_aft_rms_bw, "{:.3f} / {:.3f}"), "0 = Camargo's stance at this speed");
    row("foot slip per stance, worst (mm)", fmt::format("{:.2f}", slip), "-");
    row("work per stride: damper (J)", fmt::format("{:.2f}", m.work_j[static_cast<int>(biomech::WorkChannel::Damper)]), "-");
    row("work per stride: thigh drive (J)",
        fmt::format("{:.2f}", m.work_j[static_cast<int>(biomech::WorkChannel::ThighDrive)]), "-");
    row("compensation (sound leg + regulator, J)", fmt::format("{:.2f}", m.compensation_work_j), "-");
  }
  if (r.gait) out += failureLines(*r.gait, 12);
  if (r.bpnn)
    row("BP network inverse: max train error", fmt::format("{:.4f} A", r.bpnn->train_max_error_a),
        fmt::format("0.026 (section 3.4, no unit); ours {:.4f} of Imax, validation {:.4f} A{}",
                    r.bpnn->train_max_error_normalized, r.bpnn->validation_max_error_a,
                    r.bpnn->from_cache ? ", from the cache" : ""));
  out += fmt::format("  real-time factor {:.1f}x ({:.2f} s simulated in {:.3f} s)\n", r.realtimeFactor(), r.simulated_s,
                     r.wall_s);
  return out;
}

}  // namespace mrknee::cli
