// The C plugin loader (issue 26): a shared library written against
// controllers/include/mrknee_controller.h, opened with dlopen, its version and
// symbols checked before anything runs, one instance per run (see the header
// for what that asks of the plugin's re-entrancy).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "controllers/external_law.h"

namespace mrknee::controllers {

// controller.plugin.params, "k=v;k2=v2" (spaces around keys and values
// trimmed, an empty string none), as ordered pairs. Throws std::invalid_argument
// naming the piece that is not `key=value`, or a key given twice.
std::vector<std::pair<std::string, std::string>> parsePluginParams(const std::string& text);

struct PluginSetup {
  std::string path;    // controller.plugin.path
  std::string params;  // controller.plugin.params
  NominalModel nominal;
  double period_s = 1e-3;
};

// Opens the library and makes one instance. InputError, naming the key
// controller.plugin.path with the path, when the file cannot be opened, a symbol
// is missing (named) or the version differs; naming controller.plugin.params
// when init refuses them (with the plugin's message).
std::shared_ptr<ExternalController> loadPlugin(const PluginSetup& setup);

// The up-front check (biomech/scenario.cpp's validation): loadPlugin, the
// instance then destroyed.
void checkPlugin(const PluginSetup& setup);

}  // namespace mrknee::controllers
