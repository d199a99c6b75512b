// libFuzzer target: the gait file parser. Bytes -> a temp file named *.csv or *.mot (MRKNEE_FUZZ_GAIT_EXT,
// set per target) -> mrknee::gaits::loadGaitFile. GaitFileError and std::invalid_argument are the
// documented rejections; any other exception, a crash or a sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "gaits/gait_file.h"

#ifndef MRKNEE_FUZZ_GAIT_EXT
#define MRKNEE_FUZZ_GAIT_EXT ".csv"
#endif

static const std::string& tempPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/mrknee_fuzz_gait_" + std::to_string(getpid()) +
           MRKNEE_FUZZ_GAIT_EXT;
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
    mrknee::gaits::loadGaitFile(path);
  } catch (const mrknee::gaits::GaitFileError&) {
    // expected: rejected file
  } catch (const std::invalid_argument&) {
    // expected: e.g. a fit that the samples cannot support
  }
  std::remove(path.c_str());
  return 0;
}
