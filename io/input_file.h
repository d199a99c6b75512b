// Reading a file the user named: its whole text, or InputError (exit status 2)
// that names the file and what it was for.
#pragma once

#include <string>

namespace mrknee::io {

// what: "scenario file", "sweep file", ...
std::string readInputFile(const std::string& path, const std::string& what);

}  // namespace mrknee::io
