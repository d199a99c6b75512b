// libFuzzer target: the scenario parser. Bytes -> mrknee::io::applyYaml over the defaults.
// InputError is the documented rejection; any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/errors.h"
#include "biomech/scenario.h"
#include "io/scenario_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A copy of the defaults, built once: the default constructor derives the damper's parameters (a
  // twentieth of the target's time under the sanitizers; fuzz/README.md, "Speed").
  static const mrknee::biomech::Scenario defaults;
  mrknee::biomech::Scenario scenario = defaults;
  try {
    mrknee::io::applyYaml(scenario, text, "fuzz");
  } catch (const mrknee::InputError&) {
    // expected: bad input
  }
  return 0;
}
