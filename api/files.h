// The library API's files for the command line (docs/ARCHITECTURE.md, "What a
// run writes"): run directories written whole, files written atomically, the
// messages that locate a key in its file, a damper test record, and the one
// table of metrics looked up by name (io/metric_fields.h). The record's type
// (io::DamperRecord) is the honest interface, so it is exposed as is.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "api/mrknee.h"
#include "io/damper_data.h"

namespace mrknee::api {

// The file whole or not at all (a temporary name renamed into place).
void writeFileAtomically(const std::string& path, const std::string& content);
// base, or base-2, base-3, ...: the first that does not exist (default run directories).
std::string freshRunDirectory(const std::string& base);
// The time now, ISO 8601 UTC (run.json's start time).
std::string utcNow();
// A run directory of a scenario and its result, all at once (io/outputs.h
// writeRunDirectory): extra_files are further files of it (name, content),
// written after and so over the run's own.
void writeRunDirectory(const std::string& dir, const biomech::Scenario& s, const biomech::RunResult& r,
                       const std::string& start_time_utc, bool overwrite = false, bool plots = true,
                       const std::vector<std::pair<std::string, std::string>>& extra_files = {});
// run.json of a result (what depends on the machine and the clock).
std::string runJson(const biomech::RunResult& r, const std::string& start_time_utc);
// An InputError's message with the file and line of the key it names (path "": unchanged).
std::string locateKeyError(const std::string& path, const std::string& message);

// A metric of the one table by its name in metrics.json (std::logic_error for a name it lacks).
double metricValue(const biomech::Metrics& m, const std::string& name);
// A whole-cycle walk's figure of metrics.json by its name there; NaN where the file has null.
double walkFigure(const biomech::WalkSummary& g, const std::string& name);
// compare's walking columns, as the table orders them.
std::vector<std::string> compareWalkColumns();

// A damper test record (t, x, current, force; io/damper_data.h), and one as CSV.
io::DamperRecord readDamperRecord(const std::string& path);
std::string damperRecordCsv(const actuators::DamperMotion& m, const std::vector<double>& force_n);

}  // namespace mrknee::api
