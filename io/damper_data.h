// A damper test rig's record, as `mrknee damper identify` reads it: a CSV file
// with a header row and the columns (any order, more are ignored; # lines are
// comments)
//   time_s, displacement_mm, velocity_mm_s, current_A, force_N
// where current_A and force_N are required, and either time_s and
// displacement_mm (the velocity then by differentiation, velocityByDifferences)
// or displacement_mm and velocity_mm_s (time_s then optional, but needed by laws
// with memory). Bad data throws InputError naming the file, line and column.
#pragma once

#include <string>
#include <vector>

#include "actuators/damper_response.h"

namespace mrknee::io {

struct DamperRecord {
  actuators::DamperMotion motion;
  std::vector<double> force_n;
  std::vector<int> line;       // the file line of every row, for messages
  bool has_time = false, velocity_measured = false;
};

DamperRecord readDamperRecord(const std::string& path);
DamperRecord parseDamperRecord(const std::string& text, const std::string& origin);

// Second-order differences on a possibly uneven grid: the three-point central
// formula inside (exact for a parabola through the three samples), the
// three-point one-sided formula at both ends.
std::vector<double> velocityByDifferences(const std::vector<double>& t, const std::vector<double>& x);

// The same columns, ready for readDamperRecord.
std::string damperRecordCsv(const actuators::DamperMotion& m, const std::vector<double>& force_n);

}  // namespace mrknee::io
