// The two kinds of failure the program tells apart (docs/ARCHITECTURE.md exit codes).
#pragma once

#include <stdexcept>
#include <string>

namespace mrknee {

// Bad input: exit status 2. The message names the file, line and key.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// The simulation itself failed (divergence, stroke limit as an error): exit status 3.
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace mrknee
