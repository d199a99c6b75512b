// `mrknee gait list` and `mrknee gait show`: the reference gaits, as tables.
#pragma once

#include <string>

namespace mrknee::cli {

struct GaitShowOptions {
  std::string name;  // a built-in, zuo2021-table2, library, or a gait file
  double speed_mps = 1.16, incline_deg = 0.0;
  bool extrapolate = false;
  std::string out_file;  // "" = stdout
  double cycle_s = 0;    // a gait-percent file's stride time (0 = the gait's own)
};

int gaitListCommand();
int gaitShowCommand(const GaitShowOptions& o);
// The seed's six-sine representation (eq. 1-2) refitted to a gait, as Table 2.
int gaitSinesCommand(const GaitShowOptions& o);

}  // namespace mrknee::cli
