#pragma once
namespace mrknee::cli {
// From the CMake project version (cli/CMakeLists.txt).
inline constexpr const char* kVersion = MRKNEE_VERSION;
}  // namespace mrknee::cli
