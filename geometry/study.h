// The geometry comparison (`mrknee geometry [VARIANTS.yaml] [--out DIR]`, the
// Python module's mrknee.geometry): hinge-linkage variants, each a scenario
// over a base, analysed over their reference gait (stroke, moment arm, braking
// torque, toggles; MODEL.md "Hinge linkage") and written as CSV files and
// plots. The computations are geometry/variants.h, which stays pure math; this
// part reads variants files and resolves gaits, so it is a target of its own
// (mrknee_geometry_study) over biomech/. Tracking metrics are left to the sweep
// engine: the variants are written as a sweep list for `mrknee sweep`.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "biomech/scenario.h"
#include "geometry/variants.h"

namespace mrknee::geometry {

// One variant: scenario keys over the base, in the file's order.
struct GeometryVariant {
  std::string name;
  std::vector<std::pair<std::string, std::string>> keys;  // key, value as YAML text
  int line = 0;                                          // in the variants file (1-based)
  biomech::Scenario scenario;                            // base + keys, validated
};

struct VariantsFile {
  std::string path;  // "" when built in
  std::string base;  // the base scenario file as given ("" = built-in), and resolved:
  std::string base_resolved;
  std::vector<GeometryVariant> variants;
};

// The seed's linkage alone (seed section 2.1: lCB 45 mm, lCD 240 mm, psi0 0).
VariantsFile seedVariants();
// Reads a variants file: `base:` (optional, relative to the file) and
// `variants:` (a list of maps, each with `name` and scenario keys). Throws
// InputError naming the file and line for anything wrong.
VariantsFile loadVariantsFile(const std::string& path);
// One variant of a whole scenario (named as the scenario), validated.
VariantsFile scenarioVariant(const biomech::Scenario& s);
// The variants as a sweep `list:` file (one row of keys per variant, the same base).
std::string variantsAsSweepList(const VariantsFile& f);

// A variant over its scenario's resolved gait and damper law. A warning of the
// gait's resolution (e.g. an extrapolated speed) goes to *warning when given.
// Throws InputError or std::invalid_argument (a gait library's own checks).
VariantReport analyzeScenarioVariant(const GeometryVariant& v, std::string* warning = nullptr);

// DIR/geometry.csv: one row per variant (stroke, arms at 10/30/60 deg, largest braking torques, toggle).
std::string geometrySummaryCsv(const std::vector<VariantReport>& reports);
// DIR/curves.csv: long format, one row per point of one curve of one variant.
std::string geometryCurvesCsv(const std::vector<VariantReport>& reports);

// Writes DIR/geometry.csv, curves.csv, variants_sweep.yaml and the plots
// (moment_arm, damper_length, braking_torque, braking_torque_vs_knee). Returns
// the warnings for the user: plots not made (no gnuplot).
std::vector<std::string> writeGeometryStudy(const std::string& dir, const VariantsFile& f,
                                            const std::vector<VariantReport>& reports, bool* plotted = nullptr);

}  // namespace mrknee::geometry
