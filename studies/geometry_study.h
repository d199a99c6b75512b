// The geometry comparison (`mrknee geometry [VARIANTS.yaml] [--out DIR]`, the
// Python module's mrknee.geometry): hinge-linkage variants, each a scenario
// over a base, analysed over their reference gait (stroke, moment arm, braking
// torque, toggles; MODEL.md "Hinge linkage") and written as CSV files and
// plots. The computations are geometry/variants.h, which stays pure math; this
// part resolves the variants' gaits and damper laws, so it lives above biomech/
// (studies/, docs/ARCHITECTURE.md); the variants files are io/variants_file.h.
// Tracking metrics are left to the sweep engine: the variants are written as a
// sweep list for `mrknee sweep`.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "biomech/scenario.h"
#include "geometry/variants.h"
#include "io/variants_file.h"

namespace mrknee::studies {

// A variant over its scenario's resolved gait and damper law. A warning of the
// gait's resolution (e.g. an extrapolated speed) goes to *warning when given.
// Throws InputError or std::invalid_argument (a gait library's own checks).
geometry::VariantReport analyzeScenarioVariant(const io::GeometryVariant& v, std::string* warning = nullptr);

// DIR/geometry.csv: one row per variant (stroke, arms at 10/30/60 deg, largest braking torques, toggle).
std::string geometrySummaryCsv(const std::vector<geometry::VariantReport>& reports);
// DIR/curves.csv: long format, one row per point of one curve of one variant.
std::string geometryCurvesCsv(const std::vector<geometry::VariantReport>& reports);

// Writes DIR/geometry.csv, curves.csv, variants_sweep.yaml and the plots
// (moment_arm, damper_length, braking_torque, braking_torque_vs_knee). Returns
// the warnings for the user: plots not made (no gnuplot).
std::vector<std::string> writeGeometryStudy(const std::string& dir, const io::VariantsFile& f,
                                            const std::vector<geometry::VariantReport>& reports, bool* plotted = nullptr);

}  // namespace mrknee::studies
