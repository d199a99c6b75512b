// Running the built mrknee program from a test: its exit status and everything
// it printed (stdout and stderr together); and reading back a file it wrote.
#pragma once

#include <sys/wait.h>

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

}  // namespace mrknee::testing
