#include "cli/sweep_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "biomech/errors.h"
#include "cli/sweep_progress.h"
#include "sweeps/engine.h"

namespace mrknee::cli {

namespace fs = std::filesystem;

int sweepCommand(const SweepOptions& o) {
  try {
    const sweeps::SweepSpec spec = sweeps::loadSweep(o.sweep_file);
    sweeps::SweepRunOptions r;
    r.out_dir = o.out_dir.empty() ? "runs/sweep-" + fs::path(o.sweep_file).stem().string() : o.out_dir;
    // As simulate and compare: a finished sweep is not rerun over silently.
    if (!o.resume && !o.force && fs::exists(fs::path(r.out_dir) / "sweep.yaml"))
      throw InputError(r.out_dir + ": holds a sweep already; nothing was overwritten (--resume to run what is missing, "
                       "--force to run it all again)");
    r.jobs = o.jobs;
    r.shard = !o.shard.empty() ? sweeps::parseShard(o.shard) : sweeps::shardFromSlurm().value_or(sweeps::Shard{});
    r.resume = o.resume, r.keep_runs = o.keep_runs, r.plots = !o.no_plots;
    SweepProgress progress(o.quiet);
    r.progress = [&progress](size_t, size_t total, bool ok) { progress.conditionDone(total, ok); };
    sweeps::SweepSummary s;
    try {
      s = sweeps::runSweep(spec, r);
    } catch (...) {
      progress.finish();
      throw;
    }
    progress.finish();
    if (!o.quiet)
      for (const auto& w : s.warnings) std::cerr << "mrknee: warning: " << w << "\n";
    if (!o.quiet)
      std::cout << fmt::format("{} conditions (shard {}/{}): {} ok, {} stroke-limit or trips, {} failed, {} invalid; "
                               "{} run, {} resumed, {:.1f} s\n"
                               "  files in {}\n",
                               s.in_shard, r.shard.index + 1, r.shard.count, s.ok, s.warned, s.failed, s.invalid, s.ran,
                               s.skipped, s.wall_s, r.out_dir);
    return s.failed + s.invalid > 0 ? 3 : 0;
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  }
}

int mergeCommand(const MergeOptions& o) {
  try {
    const sweeps::MergeSummary m = sweeps::mergeShards(o.dirs, o.out_file, [&o](const std::string& w) {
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
