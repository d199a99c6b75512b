#include "io/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/errors.h"

namespace mrknee::io {

std::string readInputFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mrknee::io
