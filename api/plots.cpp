// The library API's figures (api/plots.h): io/'s gnuplot figures behind the one door.
#include "api/plots.h"

#include "io/run_plots.h"

namespace mrknee::api {

void plotLines(const io::PlotSpec& spec, const std::string& base_path) { io::plotLines(spec, base_path); }
bool runPlotsEnabled() { return io::runPlotsEnabled(); }
std::string writeComparePlots(const std::string& plots_dir, const std::vector<std::string>& names,
                              const std::vector<biomech::Scenario>& scenarios,
                              const std::vector<const biomech::RunResult*>& results) {
  return io::writeComparePlots(plots_dir, names, scenarios, results);
}

}  // namespace mrknee::api
