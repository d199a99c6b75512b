// `mrknee geometry [VARIANTS.yaml] [--out DIR]`: hinge-linkage variants over the
// reference gait (stroke, moment arm, braking torque, toggles; MODEL.md "Hinge
// linkage"). The computations are geometry/variants.h; this is the file format,
// the outputs and the command line. Tracking metrics are left to the sweep
// engine: the variants are written as a sweep list for `mrknee sweep`.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "biomech/scenario.h"

namespace CLI {
class App;
}

namespace mrknee::cli {

struct GeometryOptions {
  std::string variants_file;  // "" = the seed's variant alone
  std::string out_dir;        // "" = runs/geometry-<file stem> (runs/geometry-seed)
  bool quiet = false;
};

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
// The variants as a sweep `list:` file (one row of keys per variant, the same base).
std::string variantsAsSweepList(const VariantsFile& f);

int geometryCommand(const GeometryOptions& o);
// Adds the `geometry` subcommand to app; `action` is set to run it when parsed.
void addGeometryCommand(CLI::App& app, std::function<int()>& action);

}  // namespace mrknee::cli
