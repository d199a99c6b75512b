// The program's version (the CMake project version): written into every
// resolved scenario, metrics.json, run.json and the .mot headers. Defined in
// version.cpp, the one file compiled with it, so that a new version recompiles
// one file.
#pragma once
namespace mrknee {
extern const char* const kVersion;
}  // namespace mrknee
