#include "cli/sweep_command.h"

#include <fmt/format.h>

#include <iostream>

#include "api/mrknee.h"
#include "base/errors.h"
#include "cli/sweep_progress.h"

namespace mrknee::cli {

int sweepCommand(const SweepOptions& o) {
  try {
    api::SweepRequest r;
    r.path = o.sweep_file, r.out_dir = o.out_dir, r.jobs = o.jobs, r.shard = o.shard;
    r.resume = o.resume, r.force = o.force, r.keep_runs = o.keep_runs, r.plots = !o.no_plots;
    r.allow_large = o.allow_large;
    SweepProgress progress(o.quiet);
    r.progress = [&progress](size_t, size_t total, bool ok) { progress.conditionDone(total, ok); };
    api::SweepOutcome out;
    try {
      out = api::sweep(r);
    } catch (...) {
      progress.finish();
      throw;
    }
    progress.finish();
    const sweeps::SweepSummary& s = out.summary;
    if (!o.quiet) {
      for (const auto& w : s.warnings) std::cerr << "mrknee: warning: " << w << "\n";
      std::cout << fmt::format("{} conditions (shard {}/{}): {} ok, {} stroke-limit or trips, {} failed or fell, {} invalid; "
                               "{} run, {} resumed, {:.1f} s\n"
                               "  files in {}\n",
                               s.in_shard, out.shard.index + 1, out.shard.count, s.ok, s.warned, s.failed, s.invalid,
                               s.ran, s.skipped, s.wall_s, out.out_dir);
    }
    return s.failed + s.invalid > 0 ? 3 : 0;
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  }
}

int mergeCommand(const MergeOptions& o) {
  try {
    const sweeps::MergeSummary m = api::mergeSweeps(o.dirs, o.out_file, [&o](const std::string& w) {
      if (!o.quiet) std::cerr << "mrknee: warning: " << w << "\n";
    });
    if (!o.quiet) std::cout << fmt::format("{} conditions merged into {}\n", m.conditions, m.out_file);
    return 0;
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace mrknee::cli
