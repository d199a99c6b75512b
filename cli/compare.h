// `mrknee compare`: the same scenario under several controllers, on equal terms
// (same plant, sensors and damper), as one table.
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "api/keys.h"
#include "api/mrknee.h"

namespace mrknee::cli {

struct CompareOptions {
  std::string scenario_file;
  std::vector<std::string> sets;
  std::vector<std::string> controllers = api::comparedByDefault();
  std::string out_dir;  // "" = runs/compare-<scenario name>
  int jobs = 1;
  bool force = false;  // replace an existing --out directory
  bool quiet = false;
  bool bound = false;  // add the passivity bound's row and each controller's efficiency (bench mode)
};

struct CompareRow {
  std::string controller;
  biomech::RunResult result;
  // With --bound: the bound's cost (bound/bound.h) of this run, and the bound's
  // cost over it (1: as good as any schedule on this plant). NaN without.
  double cost_deg2_s = NAN, efficiency = NAN;
};

// The first line: the scenario's name, its mode and the evaluated cycles or strides.
std::string compareTitle(const biomech::Scenario& s);
// A --controllers entry is a law's name or plugin:PATH, controller.type plugin
// with that library (its params those of the base scenario's
// controller.plugin.params). Its row's name, in the table and as its run
// directory: the law's, or plugin-STEM (the file's stem without "lib").
inline constexpr std::string_view kPluginPrefix = "plugin:";
std::string compareRowName(const std::string& entry);
// The base scenario under one entry.
void applyCompareEntry(biomech::Scenario& s, const std::string& entry);
// Whole-cycle walking (rows with stride figures): the walking columns instead of the bench's.
std::string compareCsv(const std::vector<CompareRow>& rows);
std::string compareTable(const std::vector<CompareRow>& rows);
int compareCommand(const CompareOptions& o);

}  // namespace mrknee::cli
