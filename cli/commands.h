// The subcommands of the mrknee program, callable from main() and from tests.
#pragma once

#include <string>
#include <vector>

namespace mrknee::cli {

struct SimulateOptions {
  std::string scenario_file;  // "" = the built-in default scenario
  std::vector<std::string> sets;
  std::string out_dir;        // "" = runs/<scenario name>, or -2, -3, ... if that exists
  bool force = false;         // replace an existing --out directory
  bool quiet = false;
};

// Exit status: 0 success, 2 bad input, 3 the simulation failed (docs/ARCHITECTURE.md).
int simulateCommand(const SimulateOptions& o);
int scenarioShowCommand();
int scenarioKeysCommand();
int main(int argc, char** argv);

}  // namespace mrknee::cli
