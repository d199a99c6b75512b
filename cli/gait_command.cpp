#include "cli/gait_command.h"

#include <fmt/format.h>

#include <iostream>

#include "biomech/errors.h"
#include "biomech/scenario.h"
#include "cli/outputs.h"

namespace mrknee::cli {

int gaitListCommand() {
  std::cout << fmt::format("{:<26} {:>9} {:>9} {:>9}  {}\n", "name", "speed m/s", "incline", "stride s", "source");
  for (const gaits::GaitCurves& g : gaits::builtinGaits())
    std::cout << fmt::format("{:<26} {:>9.3f} {:>9.1f} {:>9.3f}  {}\n", g.name, g.speed_mps, g.incline_deg,
                             g.stride_time_s, g.citation.substr(0, 60));
  const auto range = gaits::gaitForRange();
  std::cout << fmt::format("{:<26} the seed's eq. 1-2 with Table 2 as printed (Zuo et al. 2021)\n", gaits::kSeedGaitName)
            << fmt::format("{:<26} interpolated: --speed {:.2f}..{:.2f} m/s, --incline {:.0f}..{:.0f} deg\n", "library",
                           range.speed_min_mps, range.speed_max_mps, range.incline_min_deg, range.incline_max_deg)
            << "or the path of a CSV or OpenSim .mot/.sto file\n";
  return 0;
}

int gaitShowCommand(const GaitShowOptions& o) {
  biomech::Scenario s;
  const bool is_file = o.name.find('/') != std::string::npos || o.name.find('.') != std::string::npos;
  (is_file ? s.gait.file : s.gait.source) = o.name;
  s.gait.speed_mps = o.speed_mps;
  s.gait.incline_deg = o.incline_deg;
  s.gait.extrapolate = o.extrapolate;
  s.gait.cycle_s = 0;
  biomech::ResolvedGait g{};
  std::string warning;
  try {
    g = biomech::resolveGait(s, &warning);
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  }
  if (!warning.empty()) std::cerr << "mrknee: warning: " << warning << "\n";
  // The description goes to stderr, so the CSV itself loads back as a gait.file.
  std::cerr << fmt::format("{}: stride {:.3f} s, speed {:.3f} m/s, incline {:.1f} deg\n", g.curves.name, g.cycle_s,
                           g.curves.speed_mps, g.curves.incline_deg);
  std::string csv = "gait_percent,thigh_sagittal_deg,knee_flexion_deg,shank_deg\n";
  for (int pct = 0; pct <= 100; ++pct) {
    const double p = pct / 100.0, th = g.curves.thigh_deg.value(p), kn = g.curves.knee_deg.value(p);
    csv += fmt::format("{},{:.4f},{:.4f},{:.4f}\n", pct, th, kn, th - kn);
  }
  if (o.out_file.empty())
    std::cout << csv;
  else
    writeFileAtomically(o.out_file, csv);
  return 0;
}

}  // namespace mrknee::cli
