// The fuzzed bytes as a file, for the targets whose parser reads a path (the
// sweep, gait, variants and damper files are read from disk, as users give
// them). One path per process (libFuzzer's -fork and -jobs run several), in
// $TMPDIR or /tmp, rewritten for each input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace mrknee::fuzz {

inline std::string inputPath(const std::string& stem, const std::string& ext) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/mrknee_fuzz_" + stem + "_" + std::to_string(getpid()) + ext;
}

inline void writeInput(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace mrknee::fuzz
