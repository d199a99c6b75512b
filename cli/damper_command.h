// `mrknee damper curve` (the seed's Fig. 9 and 12 for any law) and `mrknee
// damper identify` (a law fitted to a test rig's record).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "api/mrknee.h"

namespace CLI {
class App;
}

namespace mrknee::cli {

// The test itself (amplitude, frequency, currents, Table 4, noise) is the
// library API's request.
struct DamperCurveOptions : api::DamperTestRequest {
  std::string scenario_file;  // the damper keys of a scenario ("" = defaults)
  std::vector<std::string> sets;
  std::string model;          // "" = the scenario's damper.model
  std::string out_dir;        // "" = the CSV on stdout
  bool force = false;
};

struct DamperIdentifyOptions {
  std::string data_file, model = "sigmoid", current_dependence = "linear";
  std::string scenario_file;  // start values and fixed parameters
  double current_tolerance_a = 0.01;
  bool fit_shape = false;     // also Bingham's v_s, Bouc-Wen's k0, gamma, beta
  bool joint_only = false;    // no per-level stage (currents that vary continuously)
  std::string out_file;       // "" = the section on stdout after the report
  bool quiet = false;
};

int damperCurveCommand(const DamperCurveOptions& o);
int damperIdentifyCommand(const DamperIdentifyOptions& o);
// Adds `damper curve` and `damper identify`; sets action when one was parsed.
void addDamperCommand(CLI::App& app, std::function<int()>& action);

}  // namespace mrknee::cli
