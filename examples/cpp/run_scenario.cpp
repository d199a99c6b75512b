// Runs a scenario through the installed library API (api/mrknee.h): the
// default bench (the seed's test), each argument a key=value as `mrknee
// simulate --set` takes it; prints the swing's RMS tracking error.
#include <cstdio>

#include "api/mrknee.h"
#include "base/errors.h"

int main(int argc, char** argv) {
  try {
    mrknee::biomech::Scenario scenario;  // the defaults, as `mrknee simulate`
    for (int i = 1; i < argc; ++i) mrknee::api::applySet(scenario, argv[i], "argument");
    const mrknee::api::Simulation sim = mrknee::api::simulate(mrknee::api::prepareScenario(scenario));
    std::printf("swing_rms_error_deg %.17g\n", sim.result.metrics.swing_rms_error_deg);
    return 0;
  } catch (const mrknee::InputError& e) {  // exit statuses as the program's (docs/ARCHITECTURE.md)
    std::fprintf(stderr, "run_scenario: %s\n", e.what());
    return 2;
  } catch (const mrknee::SimulationError& e) {
    std::fprintf(stderr, "run_scenario: %s\n", e.what());
    return 3;
  }
}
