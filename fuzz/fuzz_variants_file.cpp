// libFuzzer target: the geometry variants file parser of `mrknee geometry`.
// Bytes -> a temp file -> mrknee::io::loadVariantsFile (each variant's keys
// over the base, validated), then its translation to a sweep list. InputError
// is the documented rejection; any other exception, a crash or a sanitizer
// report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "base/errors.h"
#include "io/variants_file.h"

static const std::string& tempPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/mrknee_fuzz_variants_" + std::to_string(getpid()) + ".yaml";
  }();
  return path;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = tempPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    mrknee::io::variantsAsSweepList(mrknee::io::loadVariantsFile(path));
  } catch (const mrknee::InputError&) {
    // expected: bad input
  }
  std::remove(path.c_str());
  return 0;
}
