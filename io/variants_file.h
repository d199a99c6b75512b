// Variants files (`mrknee geometry VARIANTS.yaml`): hinge-linkage variants, each
// a set of scenario keys over a base scenario, and their translation to a
// sweep `list:` for the tracking metrics. The analysis of the variants is
// studies/geometry_study.h.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "biomech/scenario.h"

namespace mrknee::io {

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

}  // namespace mrknee::io
