// Issue 25, item 5: a walk's loads.sto is usable as OpenSim external loads. Its
// ground reaction columns are named as OpenSim's ExternalForce finds them (a
// prefix then x, y, z: Storage::getColumnIndicesForIdentifier), the example
// ExternalLoads file's identifiers each find exactly one triple, and the point
// of application (the centre of pressure) lies under the prosthetic foot
// whenever it bears load.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "base/units.h"
#include "io/scenario_yaml.h"
#include "program_run.h"
#include "viz/viz.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;
using namespace mrknee;

namespace {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << "no column " << name;
    return static_cast<size_t>(it - header.begin());
  }
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, sep);) out.push_back(c);
  return out;
}

Table readTable(const std::string& text, char sep, bool storage) {
  std::stringstream in(text);
  std::string line;
  if (storage)
    while (std::getline(in, line) && line != "endheader") {
    }
  Table t;
  std::getline(in, line);
  t.header = split(line, sep);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& c : split(line, sep)) row.push_back(c.empty() ? NAN : std::strtod(c.c_str(), nullptr));
    t.rows.push_back(row);
  }
  return t;
}

class LoadsSto : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(mrknee::testing::scratchPath("loads-sto"));
    fs::remove_all(*dir_);
    const auto r = runProgram("simulate --quiet --set mode=walk --set sim.cycles=3 --set sim.eval_cycles=1 --out " +
                              (*dir_ / "run").string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* LoadsSto::dir_ = nullptr;

}  // namespace

TEST_F(LoadsSto, ColumnsAreOpenSimsExternalForceTriples) {
  const std::string sto = slurp(*dir_ / "run/loads.sto");
  const Table t = readTable(sto, '\t', true);
  const std::vector<std::string> want{"time",
                                      "knee_torque_Nm",
                                      "damper_force_N",
                                      "pylon_load_N",
                                      "prosthesis_ground_force_vx",
                                      "prosthesis_ground_force_vy",
                                      "prosthesis_ground_force_vz",
                                      "prosthesis_ground_force_px",
                                      "prosthesis_ground_force_py",
                                      "prosthesis_ground_force_pz",
                                      "prosthesis_ground_torque_x",
                                      "prosthesis_ground_torque_y",
                                      "prosthesis_ground_torque_z"};
  EXPECT_EQ(t.header, want);
  // The header says what the table holds (OpenSim reads nRows and nColumns).
  EXPECT_NE(sto.find("nColumns=" + std::to_string(want.size()) + "\n"), std::string::npos);
  EXPECT_NE(sto.find("nRows=" + std::to_string(t.rows.size()) + "\n"), std::string::npos);
  for (const auto& row : t.rows) ASSERT_EQ(row.size(), want.size());
  // The example's identifiers: each is the prefix of exactly three columns, x, y, z in order.
  const std::string xml = slurp(fs::path(MRKNEE_SOURCE_DIR) / "examples/opensim/external_loads.xml");
  for (const char* tag : {"force_identifier", "point_identifier", "torque_identifier"}) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(xml, m, std::regex(std::string("<") + tag + ">([^<]+)</" + tag + ">"))) << tag;
    const std::string id = m[1];
    std::vector<std::string> found;
    for (const auto& h : t.header)
      if (h.compare(0, id.size(), id) == 0) found.push_back(h.substr(id.size()));
    EXPECT_EQ(found, (std::vector<std::string>{"x", "y", "z"})) << tag << " " << id;
  }
  EXPECT_NE(xml.find("<datafile>loads.sto</datafile>"), std::string::npos);
  // The force is timeseries.csv's ground reaction, row for row.
  const Table ts = readTable(slurp(*dir_ / "run/timeseries.csv"), ',', false);
  ASSERT_EQ(ts.rows.size(), t.rows.size());
  for (size_t i = 0; i < t.rows.size(); i += 97) {
    EXPECT_EQ(t.rows[i][t.column("prosthesis_ground_force_vy")], ts.rows[i][ts.column("grf_y_N")]) << i;
    EXPECT_EQ(t.rows[i][t.column("prosthesis_ground_force_vx")], ts.rows[i][ts.column("grf_x_N")]) << i;
  }
}

TEST_F(LoadsSto, TheCentreOfPressureLiesUnderTheFootInStance) {
  const biomech::Scenario s = io::loadScenario((*dir_ / "run/scenario.yaml").string());
  const Table t = readTable(slurp(*dir_ / "run/loads.sto"), '\t', true);
  const Table ts = readTable(slurp(*dir_ / "run/timeseries.csv"), ',', false);
  viz::LegDims dims;
  dims.linkage = s.linkage;
  dims.thigh_length_m = s.thigh.length_m;
  dims.shank_length_m = s.shank.length_m;
  const viz::Vec2 heel(s.foot.heel_m[0], s.foot.heel_m[1]), toe(s.foot.toe_m[0], s.foot.toe_m[1]);
  // The recorded hip is the body's; the socket keeps the thigh's hip point within
  // about 1 cm of it (render/scene.cpp): 15 mm beyond the foot's spheres is allowed.
  const double slack = s.foot.radius_m + 0.015;
  int loaded = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const double fy = t.rows[i][t.column("prosthesis_ground_force_vy")];
    if (fy <= s.walk.contact_threshold_n) continue;
    ++loaded;
    const double thigh = ts.rows[i][ts.column("thigh_deg")] * kRadPerDeg, knee = ts.rows[i][ts.column("knee_deg")] * kRadPerDeg;
    const viz::Vec2 hip(ts.rows[i][ts.column("hip_x_m")], ts.rows[i][ts.column("hip_y_m")]);
    const viz::LegPoints p = viz::legPoints(dims, hip, thigh, knee);
    const Eigen::Rotation2Dd shank(thigh - knee);
    const double x_heel = (p.ankle + shank * heel).x(), x_toe = (p.ankle + shank * toe).x();
    const double px = t.rows[i][t.column("prosthesis_ground_force_px")];
    ASSERT_GE(px, std::min(x_heel, x_toe) - slack) << "t = " << t.rows[i][0];
    ASSERT_LE(px, std::max(x_heel, x_toe) + slack) << "t = " << t.rows[i][0];
    // On the level ground (y = 0): the spheres' lowest points (biomech/terrain.cpp),
    // below it by the depth at which the Hunt-Crossley law f = k depth^1.5 (1 + 1.5 c
    // depth') bears the load: the Hertz depth of the whole load on one sphere, times
    // at most 1.5 for unloading at up to 0.3 m/s with c = 1 s/m ((1 - 0.45)^(-2/3)).
    const double depth = std::pow(fy / s.contact.stiffness_n_per_m15, 2.0 / 3.0);
    const double py = t.rows[i][t.column("prosthesis_ground_force_py")];
    ASSERT_LE(py, 1e-6) << "t = " << t.rows[i][0];
    ASSERT_GE(py, -1.5 * depth) << "t = " << t.rows[i][0];
    EXPECT_EQ(t.rows[i][t.column("prosthesis_ground_force_pz")], 0.0);
    EXPECT_EQ(t.rows[i][t.column("prosthesis_ground_torque_z")], 0.0);
  }
  EXPECT_GT(loaded, 1000) << "three strides have about 1.7 s of stance at 1 kHz";
  // Off the ground the point holds where the foot last bore load: never the origin mid-walk.
  for (size_t i = 1; i < t.rows.size(); ++i)
    if (t.rows[i][t.column("prosthesis_ground_force_vy")] <= 0)
      ASSERT_EQ(t.rows[i][t.column("prosthesis_ground_force_px")], t.rows[i - 1][t.column("prosthesis_ground_force_px")]);
}
