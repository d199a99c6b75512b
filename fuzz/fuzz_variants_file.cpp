// libFuzzer target: the geometry variants file parser of `mrknee geometry`.
// Bytes -> a temp file -> mrknee::io::loadVariantsFile (each variant's keys
// over the base, validated), then its translation to a sweep list. InputError
// is the documented rejection; any other exception, a crash or a sanitizer
// report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "base/errors.h"
#include "fuzz/input_file.h"
#include "io/variants_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = mrknee::fuzz::inputPath("variants", ".yaml");
  mrknee::fuzz::writeInput(path, data, size);
  try {
    mrknee::io::variantsAsSweepList(mrknee::io::loadVariantsFile(path));
  } catch (const mrknee::InputError&) {
    // expected: bad input
  }
  std::remove(path.c_str());
  return 0;
}
