#include "controllers/plugin_law.h"

#include <dlfcn.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "base/errors.h"
#include "controllers/include/mrknee_controller.h"

namespace mrknee::controllers {

namespace {

const std::string kPathKey = "key controller.plugin.path: ";
const std::string kParamsKey = "key controller.plugin.params: ";

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// The open library; dlclose when the last instance made from it is gone.
struct Library {
  void* dl = nullptr;
  decltype(&mrknee_controller_api_version) api_version = nullptr;
  decltype(&mrknee_controller_init) init = nullptr;
  decltype(&mrknee_controller_step) step = nullptr;
  decltype(&mrknee_controller_reset) reset = nullptr;
  decltype(&mrknee_controller_destroy) destroy = nullptr;
  ~Library() {
    if (dl) dlclose(dl);
  }
};

template <class F>
void bindSymbol(const Library& lib, const std::string& path, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(lib.dl, name));
  if (!f) throw InputError(kPathKey + path + ": the plugin has no symbol " + name + " (controllers/include/mrknee_controller.h)");
}

std::shared_ptr<Library> openLibrary(const std::string& path) {
  if (path.empty()) throw InputError(kPathKey + "empty; controller.type plugin needs a shared library");
  auto lib = std::make_shared<Library>();
  // RTLD_LOCAL: two plugins may export the same names. A path without a slash
  // would make dlopen search the library path; "./" keeps it the file named.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  lib->dl = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->dl) {
    const char* why = dlerror();
    throw InputError(kPathKey + path + ": cannot open the plugin (" + (why ? why : "unknown") + ")");
  }
  bindSymbol(*lib, path, "mrknee_controller_api_version", lib->api_version);
  const int version = lib->api_version();
  // The structs' layouts differ between versions: an older plugin would read past its measurement's end.
  if (version != MRKNEE_CONTROLLER_API_VERSION)
    throw InputError(kPathKey + path + ": the plugin is built for mrknee_controller.h version " + std::to_string(version) +
                     ", this program has version " + std::to_string(MRKNEE_CONTROLLER_API_VERSION) +
                     (version < MRKNEE_CONTROLLER_API_VERSION
                          ? "; rebuild it against this program's header (version 2 added mrknee_measurement.damper_state)"
                          : ""));
  bindSymbol(*lib, path, "mrknee_controller_init", lib->init);
  bindSymbol(*lib, path, "mrknee_controller_step", lib->step);
  bindSymbol(*lib, path, "mrknee_controller_reset", lib->reset);
  bindSymbol(*lib, path, "mrknee_controller_destroy", lib->destroy);
  return lib;
}

mrknee_measurement toC(const Measurement& m) {
  mrknee_measurement c{};
  c.t_s = m.t_s;
  c.dt_s = m.dt_s;
  c.gait_percent = m.gait_percent;
  c.thigh_rad = m.thigh_rad;
  c.thigh_d = m.thigh_d;
  c.thigh_dd = m.thigh_dd;
  c.knee_rad = m.knee_rad;
  c.knee_d = m.knee_d;
  c.shank_ref_rad = m.shank_ref_rad;
  c.shank_ref_d = m.shank_ref_d;
  c.shank_ref_dd = m.shank_ref_dd;
  c.shank_rad = m.shank_rad();
  c.shank_d = m.shank_d();
  c.hip_ax = m.hip_ax;
  c.hip_ay = m.hip_ay;
  c.has_load = m.has_load ? 1 : 0;
  c.pylon_axial_n = m.pylon_axial_n;
  c.pylon_moment_nm = m.pylon_moment_nm;
  c.body_weight_n = m.body_weight_n;
  c.gait_event = m.gait_event;
  c.damper_state = {m.damper_state.y_mm, m.damper_state.z_mm};
  return c;
}

class PluginController : public ExternalController {
 public:
  PluginController(std::shared_ptr<Library> lib, void* handle, std::string path)
      : lib_(std::move(lib)), handle_(handle), path_(std::move(path)) {}
  ~PluginController() override { lib_->destroy(handle_); }
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  void reset() override { lib_->reset(handle_); }
  ExternalCommand step(const Measurement& m) override {
    const mrknee_measurement cm = toC(m);
    mrknee_command out{MRKNEE_COMMAND_CURRENT, 0.0, std::nan("")};
    if (const int status = lib_->step(handle_, &cm, &out); status != 0)
      throw ExternalControllerError(path_ + ": mrknee_controller_step returned " + std::to_string(status));
    if (out.kind != MRKNEE_COMMAND_CURRENT && out.kind != MRKNEE_COMMAND_TORQUE)
      throw ExternalControllerError(path_ + ": mrknee_controller_step gave the command kind " + std::to_string(out.kind));
    ExternalCommand c;
    c.kind = out.kind == MRKNEE_COMMAND_TORQUE ? ExternalCommand::Kind::Torque : ExternalCommand::Kind::Current;
    c.value = out.value;
    c.sliding_surface = out.sliding_surface;
    return c;
  }

 private:
  std::shared_ptr<Library> lib_;
  void* handle_;
  std::string path_;
};

}  // namespace

std::vector<std::pair<std::string, std::string>> parsePluginParams(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::string> seen;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(';', start), text.size());
    const std::string piece = trim(text.substr(start, end - start));
    start = end + 1;
    if (piece.empty()) continue;  // "a=1;" and "" are fine
    const size_t eq = piece.find('=');
    const std::string key = eq == std::string::npos ? "" : trim(piece.substr(0, eq));
    if (key.empty()) throw std::invalid_argument("expected key=value pieces separated by ';', found '" + piece + "'");
    if (!seen.insert(key).second) throw std::invalid_argument("the parameter " + key + " is given twice");
    out.emplace_back(key, trim(piece.substr(eq + 1)));
  }
  return out;
}

std::shared_ptr<ExternalController> loadPlugin(const PluginSetup& setup) {
  std::vector<std::pair<std::string, std::string>> params;
  try {
    params = parsePluginParams(setup.params);
  } catch (const std::invalid_argument& e) {
    throw InputError(kParamsKey + e.what());
  }
  std::shared_ptr<Library> lib = openLibrary(setup.path);
  std::vector<const char*> keys, values;
  for (const auto& [k, v] : params) {
    keys.push_back(k.c_str());
    values.push_back(v.c_str());
  }
  const NominalModel& n = setup.nominal;
  mrknee_controller_setup c{};
  c.api_version = MRKNEE_CONTROLLER_API_VERSION;
  c.period_s = setup.period_s;
  c.i_max_a = n.damper.i_max_a;
  c.nominal = {n.thigh_length_m, n.shank_mass_kg, n.shank_com_m, n.shank_inertia_kgm2, n.gravity_m_s2};
  c.n_params = params.size();
  c.param_keys = keys.data();
  c.param_values = values.data();
  char error[512] = "";
  void* handle = lib->init(&c, error, sizeof error);
  if (!handle) {
    error[sizeof error - 1] = '\0';
    throw InputError(kParamsKey + setup.path + ": mrknee_controller_init refused the parameters" +
                     (error[0] ? std::string(": ") + error : std::string()));
  }
  return std::make_shared<PluginController>(std::move(lib), handle, setup.path);
}

void checkPlugin(const PluginSetup& setup) { loadPlugin(setup); }

}  // namespace mrknee::controllers
