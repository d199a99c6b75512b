// libFuzzer target: the damper test-rig record parser of `mrknee damper identify`.
// Bytes -> mrknee::io::parseDamperRecord. InputError is the documented rejection;
// any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/errors.h"
#include "io/damper_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mrknee::io::parseDamperRecord(text, "fuzz.csv");
  } catch (const mrknee::InputError&) {
    // expected: bad input
  }
  return 0;
}
