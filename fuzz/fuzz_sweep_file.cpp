// libFuzzer target: the sweep file parser of `mrknee sweep`. Bytes ->
// mrknee::sweeps::parseSweep (grid, list and random expanded into conditions),
// then each of the first conditions' scenarios. InputError is the documented
// rejection; any other exception, a crash or a sanitizer report is a finding.
// A relative `base:` is resolved against a directory that does not exist (an
// InputError), so the fuzzer's names find no scenario file of the checkout.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/errors.h"
#include "studies/sweeps/spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mrknee::sweeps::SweepSpec spec = mrknee::sweeps::parseSweep(text, "fuzz.yaml", "/nonexistent-mrknee-fuzz");
    // A few conditions: a random draw outside its key's range is an InputError of that condition alone.
    for (size_t id = 0; id < std::min<size_t>(spec.conditions.size(), 4); ++id) {
      try {
        mrknee::sweeps::conditionScenario(spec, id);
      } catch (const mrknee::InputError&) {
      }
    }
  } catch (const mrknee::InputError&) {
    // expected: bad input
  }
  return 0;
}
