// The files a run writes (docs/ARCHITECTURE.md, "What a run writes"). Each file is
// written to a temporary name and renamed, so a killed run leaves whole files.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "biomech/run.h"

namespace mrknee::io {

void writeFileAtomically(const std::string& path, const std::string& content);

std::string timeseriesCsv(const biomech::RunResult& r);
std::string motionMot(const biomech::RunResult& r);
// Whole-cycle walking: knee torque, damper force, pylon load and the ground reaction on the
// prosthetic foot as an OpenSim ExternalForce (force, point, torque; OpenSim .sto).
std::string loadsSto(const biomech::RunResult& r);
std::string metricsJson(const biomech::Scenario& s, const biomech::RunResult& r);
std::string runJson(const biomech::RunResult& r, const std::string& start_time_utc);

// Writes every file of the run as the directory dir, all at once (a hidden
// sibling renamed into place). An existing dir is replaced only when overwrite
// is set; otherwise std::runtime_error and nothing changes. With plots (and
// runPlotsEnabled()), dir/plots/ holds the run's pictures (io/run_plots.h); a
// plot that cannot be made is a warning on stderr, never an error.
// extra_files: further files of the directory (name, content), written with the rest.
void writeRunDirectory(const std::string& dir, const biomech::Scenario& s, const biomech::RunResult& r,
                       const std::string& start_time_utc, bool overwrite = false, bool plots = true,
                       const std::vector<std::pair<std::string, std::string>>& extra_files = {});
// The time now, ISO 8601 UTC (run.json's start time).
std::string utcNow();
// base, or base-2, base-3, ...: the first that does not exist (default run directories).
std::string freshRunDirectory(const std::string& base);

}  // namespace mrknee::io
