#include "cli/gait_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "api/files.h"
#include "api/mrknee.h"
#include "base/errors.h"

namespace mrknee::cli {

using namespace api;

namespace {
// A gait by name (built-in, zuo2021-table2, library) or file path, as a walking
// scenario would resolve it (api::resolveGait). Prints the error and returns false on bad input.
bool resolveNamed(const GaitShowOptions& o, biomech::ResolvedGait& g) {
  std::string warning;
  try {
    g = api::resolveGait({o.name, o.speed_mps, o.incline_deg, o.extrapolate, o.cycle_s}, &warning);
  } catch (const InputError& e) {
    // A gait-percent file (such as `gait show --out` writes) has no stride time;
    // here it is an option of this command, not the scenario key.
    if (std::string(e.what()).rfind("key gait.cycle_s", 0) == 0)
      std::cerr << "mrknee: " << o.name << ": a gait-percent file has no stride time of its own: give it with --cycle "
                << "SECONDS (e.g. the stride time `gait show` printed when it wrote the file)\n";
    else
      std::cerr << "mrknee: " << e.what() << "\n";
    return false;
  }
  if (!warning.empty()) std::cerr << "mrknee: warning: " << warning << "\n";
  return true;
}
}  // namespace

int gaitListCommand() {
  std::cout << fmt::format("{:<26} {:>9} {:>9} {:>9}  {}\n", "name", "speed m/s", "incline", "stride s", "source");
  for (const gaits::GaitCurves& g : api::builtinGaits())
    std::cout << fmt::format("{:<26} {:>9.3f} {:>9.1f} {:>9.3f}  {}\n", g.name, g.speed_mps, g.incline_deg,
                             g.stride_time_s, g.citation.substr(0, 60));
  const auto range = api::gaitLibraryRange();
  std::cout << fmt::format("{:<26} the seed's eq. 1-2 with Table 2 as printed (Zuo et al. 2021)\n", api::seedGaitName())
            << fmt::format("{:<26} interpolated: --speed {:.2f}..{:.2f} m/s, --incline {:.0f}..{:.0f} deg\n", "library",
                           range.speed_min_mps, range.speed_max_mps, range.incline_min_deg, range.incline_max_deg)
            << "or the path of a CSV or OpenSim .mot/.sto file\n";
  return 0;
}

int gaitShowCommand(const GaitShowOptions& o) {
  biomech::ResolvedGait g{};
  if (!resolveNamed(o, g)) return 2;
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

int gaitSinesCommand(const GaitShowOptions& o) {
  biomech::ResolvedGait g{};
  if (!resolveNamed(o, g)) return 2;
  const api::GaitSines fit = api::fitGaitSines(g, o.name);
  const auto &a = fit.thigh, &b = fit.shank;
  std::string t = fmt::format("# {}: the seed's six-sine form (Zuo et al. 2021, eq. 1-2, Table 2 layout), w t = 2 pi t / T\n",
                              g.curves.name);
  t += "i,a1i,a2i,a3i,b1i,b2i,b3i\n";
  for (size_t i = 0; i < a.series.terms.size() && i < b.series.terms.size(); ++i) {
    const auto &p = a.series.terms[i], &q = b.series.terms[i];
    t += fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", i + 1, p.amp, p.freq, p.phase, q.amp, q.freq, q.phase);
  }
  t += fmt::format("# fit RMS: theta1 {:.3f} deg, theta2 {:.3f} deg\n", a.rms, b.rms);
  // Free frequencies can run away on curves the form does not suit (the seed's own
  // table is not periodic in the cycle): say so rather than print them as a result.
  for (const auto* f : {&a, &b})
    for (const auto& term : f->series.terms)
      if (!std::isfinite(term.freq) || std::abs(term.freq) > 50) {
        std::cerr << "mrknee: warning: the six-sine fit did not converge for " << g.curves.name << "\n";
        return 3;
      }
  if (o.out_file.empty())
    std::cout << t;
  else
    writeFileAtomically(o.out_file, t);
  return 0;
}

}  // namespace mrknee::cli
