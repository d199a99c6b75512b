#include "api/mrknee.h"

#include <filesystem>

#include "base/errors.h"
#include "base/parallel.h"
#include "biomech/knee_model.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"

namespace mrknee::api {

PreparedScenario prepareScenario(const biomech::Scenario& input, const std::string& origin) {
  PreparedScenario p;
  // One resolution of the gait serves the checks, the stroke and the run.
  p.model = biomech::describe(input);
  if (const std::string stroke = biomech::strokeCoverage(*p.model); !stroke.empty()) {
    if (input.stroke_limit == biomech::StrokeLimit::Error) throw InputError(stroke);
    p.warnings.push_back(io::locateKeyError(origin, stroke));
  }
  p.scenario = p.model->scenario;
  if (!p.model->warning.empty()) p.warnings.push_back(p.model->warning);
  return p;
}

Simulation simulate(const PreparedScenario& p) {
  Simulation sim{p.scenario, {}, io::utcNow()};
  sim.result = p.model ? biomech::run(p.model) : biomech::run(p.scenario);
  return sim;
}

Simulation simulate(const PreparedScenario& p, std::shared_ptr<controllers::ExternalController> controller,
                    const std::string& label) {
  Simulation sim{p.scenario, {}, io::utcNow()};
  const std::shared_ptr<const biomech::ModelDescription> model = p.model ? p.model : biomech::describe(p.scenario);
  // The inverse the scenario's torque laws would use (biomech/knee_model.cpp).
  const std::unique_ptr<actuators::BpnnInverse> bpnn =
      p.scenario.controller.inverse == biomech::Inverse::Bpnn ? biomech::makeBpnn(p.scenario) : nullptr;
  const controllers::ExternalLaw law(std::move(controller), model->nominal,
                                     controllers::InverseModel{bpnn.get()});
  sim.result = biomech::run(model, &law);
  sim.result.law_label = label;
  return sim;
}

std::vector<Simulation> simulateAll(const std::vector<PreparedScenario>& ps, int jobs) {
  // Each run builds its own Simbody system: nothing mutable is shared.
  std::vector<Simulation> sims(ps.size());
  parallelFor(ps.size(), jobs, [&](size_t i) { sims[i] = simulate(ps[i]); });
  return sims;
}

void saveRun(const Simulation& sim, const std::string& dir, bool overwrite, bool plots,
             const std::string& overwrite_option) {
  // Bad input as every other refusal (the contract above), and before anything is written.
  if (!overwrite && std::filesystem::exists(dir))
    throw InputError(dir + ": exists; nothing was overwritten (" + overwrite_option + " replaces it)");
  io::writeRunDirectory(dir, sim.scenario, sim.result, sim.start_utc, overwrite, plots);
}

}  // namespace mrknee::api
