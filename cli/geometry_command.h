// `mrknee geometry [VARIANTS.yaml] [--out DIR]`: the options, the table and the
// messages; the comparison itself is studies/geometry_study.h.
#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace mrknee::cli {

struct GeometryOptions {
  std::string variants_file;  // "" = the seed's variant alone
  std::string out_dir;        // "" = runs/geometry-<file stem> (runs/geometry-seed), numbered if it exists
  bool force = false;         // replace an existing --out directory
  bool quiet = false;
  bool bound = false;  // rank the variants by their passivity bound (mrknee bound; bench mode)
};

int geometryCommand(const GeometryOptions& o);
// Adds the `geometry` subcommand to app; `action` is set to run it when parsed.
void addGeometryCommand(CLI::App& app, std::function<int()>& action);

}  // namespace mrknee::cli
