// Running the built mrknee program from a test: its exit status and everything
// it printed (stdout and stderr together); and reading back a file it wrote.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mrknee::testing {

struct ProgramRun {
  int status;
  std::string output;
};

// timeout_s > 0: coreutils' timeout(1) stops the program after that many
// seconds (status 124; 137 when it had to be killed 10 s later).
inline ProgramRun runProgram(const std::string& args, long timeout_s = 0) {
  const std::string limit = timeout_s > 0 ? "timeout -k 10 " + std::to_string(timeout_s) + " " : "";
  const std::string cmd = limit + std::string(MRKNEE_BINARY) + " " + args + " 2>&1";
  ProgramRun r{-1, ""};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// A whole file, byte for byte ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path in the temporary directory that is this process's own: two suites on
// one machine (a developer's and CI's) must not rename each other's files away.
inline std::filesystem::path scratchPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("mrknee-" + name + "-" + std::to_string(::getpid()));
}

}  // namespace mrknee::testing
