// libFuzzer target: the gait file parser. Bytes -> a temp file named *.csv or *.mot (MRKNEE_FUZZ_GAIT_EXT,
// set per target) -> mrknee::gaits::loadGaitFile. GaitFileError and std::invalid_argument are the
// documented rejections; any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz/input_file.h"
#include "gaits/gait_file.h"

#ifndef MRKNEE_FUZZ_GAIT_EXT
#define MRKNEE_FUZZ_GAIT_EXT ".csv"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = mrknee::fuzz::inputPath("gait", MRKNEE_FUZZ_GAIT_EXT);
  mrknee::fuzz::writeInput(path, data, size);
  try {
    mrknee::gaits::loadGaitFile(path);
  } catch (const mrknee::gaits::GaitFileError&) {
    // expected: rejected file
  } catch (const std::invalid_argument&) {
    // expected: e.g. a fit that the samples cannot support
  }
  std::remove(path.c_str());
  return 0;
}
