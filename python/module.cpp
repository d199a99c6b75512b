// The compiled half of the Python module `mrknee` (python/mrknee/__init__.py is
// the other): thin bindings over the library API (api/mrknee.h), so Python
// and the command line share one validation, one run and one set of outputs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <sstream>

#include "api/mrknee.h"
#include "base/errors.h"
#include "biomech/scenario_keys.h"

namespace py = pybind11;
using namespace mrknee;

namespace {

// A Python value as the text `--set key=TEXT` takes, so that the key table's
// parsing and messages are the command line's.
std::string asSetText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();  // any size: the key's range decides
  if (py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::sequence>(v)) {
    std::string s = "[";
    for (const auto& x : v.cast<py::sequence>()) s += (s.size() > 1 ? ", " : "") + asSetText(x);
    return s + "]";
  }
  throw InputError("value " + py::repr(v).cast<std::string>() + ": expected a number, a bool, a string or a list");
}

py::object asPython(const biomech::KeyValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

const biomech::KeyDef& keyOrThrow(const std::string& key) {
  if (const biomech::KeyDef* d = biomech::findKey(key)) return *d;
  const std::string hint = biomech::closestKey(key);
  throw InputError("key " + key + ": unknown key" + (hint.empty() ? "" : " (did you mean " + hint + "?)"));
}

// A YAML single-quoted scalar: the string itself, never read as a number, a
// bool, a list or nothing (sc["name"] = "" is the empty word, not a missing value).
std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// Sets one key from a Python value: numpy scalars and arrays as their Python
// values, None refused naming the key; the key table's parsing and checks, with
// messages that name the key alone (no command-line origin).
void setKey(biomech::Scenario& s, const std::string& key, py::handle value) {
  const biomech::KeyDef& def = keyOrThrow(key);
  py::object v = py::reinterpret_borrow<py::object>(value);
  if (!py::isinstance<py::str>(v) && py::hasattr(v, "tolist")) v = v.attr("tolist")();  // numpy
  if (v.is_none()) throw InputError("key " + key + ": expected a value, found None");
  const std::string text =
      def.kind == biomech::KeyKind::Text && py::isinstance<py::str>(v) ? quoted(v.cast<std::string>()) : asSetText(v);
  api::applySet(s, key + "=" + text, "");
}

const biomech::Scenario& defaultScenario() {
  static const biomech::Scenario d;
  return d;
}

// The keys whose values differ from the default scenario's, in the table's order:
// what repr shows and pickle keeps (the rest is the default, exactly).
py::dict changedKeys(const biomech::Scenario& s) {
  py::dict d;
  for (const biomech::KeyDef& k : biomech::scenarioKeys())
    if (k.get(s) != k.get(defaultScenario())) d[py::str(k.key)] = asPython(k.get(s));
  return d;
}

biomech::Scenario scenarioFrom(const py::handle& mapping) {
  biomech::Scenario s;
  if (mapping.is_none()) return s;
  if (!py::hasattr(mapping, "items")) throw InputError("Scenario: expected a mapping of key: value");
  for (const auto& kv : mapping.attr("items")()) {
    const auto pair = kv.cast<py::tuple>();
    setKey(s, py::str(pair[0]).cast<std::string>(), pair[1]);
  }
  return s;
}

const char* kindName(biomech::KeyKind k) {
  switch (k) {
    case biomech::KeyKind::Real: return "real";
    case biomech::KeyKind::Int: return "int";
    case biomech::KeyKind::Bool: return "bool";
    case biomech::KeyKind::Text: return "text";
    case biomech::KeyKind::Vec2: return "vec2";
    case biomech::KeyKind::Vec3: return "vec3";
  }
  return "";
}

// timeseries.csv's columns (the one table, io/timeseries_columns.h): the run's
// doubles as float64 arrays, gait_event as a list of str.
py::dict timeseriesColumns(const biomech::RunResult& r) {
  const api::Timeseries t = api::timeseries(r);
  const std::vector<std::string>& names = t.names;
  const std::vector<std::vector<double>>& num = t.numbers;
  py::dict out;
  for (size_t c = 0; c < names.size(); ++c) {
    if (names[c] == "gait_event") out[py::str(names[c])] = py::cast(t.gait_event);
    else out[py::str(names[c])] = py::array_t<double>(static_cast<py::ssize_t>(num[c].size()), num[c].data());
  }
  return out;
}

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> asVector(const Doubles& a) { return std::vector<double>(a.data(), a.data() + a.size()); }

py::array_t<double> asArray(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// A Python progress callback called from the sweep's worker threads: each call
// takes the GIL; a Python exception is kept and stops the sweep, then raised.
// The callable is held borrowed (the caller's argument keeps it alive), so that
// copying this struct, which the engine does without the GIL, touches no
// reference count.
struct PyProgress {
  PyObject* fn;
  std::shared_ptr<std::optional<py::error_already_set>> raised = std::make_shared<std::optional<py::error_already_set>>();
  void operator()(size_t done, size_t total, bool ok) const {
    py::gil_scoped_acquire gil;
    try {
      py::reinterpret_borrow<py::object>(fn)(done, total, ok);
    } catch (py::error_already_set& e) {
      if (!*raised) *raised = std::move(e);
      throw std::runtime_error("the progress callback raised");
    }
  }
};

// A Python controller (controller= of simulate and sweep): called at every
// sample on the run's thread, which holds the GIL only for the call. simulate's
// is held borrowed (the caller's argument keeps it alive for the run), so that
// the run, which ends and destroys it without the GIL, touches no reference
// count; a sweep's is a condition's own copy, owned, made and let go on the
// worker thread that runs the condition (api::SweepRequest::controller). A
// Python exception is kept, ends the run (controllers/external_law.h) and its
// message becomes the run's failure.
class PyController : public controllers::ExternalController {
 public:
  explicit PyController(PyObject* fn) : fn_(fn) {}
  // Made with the GIL held by `gil`, on the thread that will run and end it.
  // The copy also keeps that thread's Python thread state for the run: without
  // it a worker thread, which has none, would make and delete one at every
  // sample's GIL acquire (about 5 us a sample measured, the README's sweep cost).
  static std::shared_ptr<PyController> owning(py::object fn, py::gil_scoped_acquire& gil) {
    auto c = std::make_shared<PyController>(fn.release().ptr());
    c->owned_ = true;
    gil.inc_ref();
    return c;
  }
  ~PyController() override {
    if (!owned_) return;
    py::gil_scoped_acquire gil;
    Py_DECREF(fn_);
    gil.dec_ref();  // owning()'s: the thread state goes when this acquire ends
  }
  PyController(const PyController&) = delete;
  PyController& operator=(const PyController&) = delete;
  void reset() override {
    py::gil_scoped_acquire gil;
    const py::handle f(fn_);
    try {
      if (py::hasattr(f, "reset")) f.attr("reset")();
    } catch (py::error_already_set& e) {
      throw controllers::ExternalControllerError(std::string("reset() raised ") + e.what());
    }
  }
  controllers::ExternalCommand step(const controllers::Measurement& m) override {
    py::gil_scoped_acquire gil;
    controllers::ExternalCommand c;
    try {
      const py::object r = py::handle(fn_)(m);  // a copy: the controller may keep it
      if (PyDict_Check(r.ptr())) {
        const py::dict d = py::reinterpret_borrow<py::dict>(r);
        if (d.size() != 1 || !d.contains("torque_nm")) throw wrongReturn(r);
        c.kind = controllers::ExternalCommand::Kind::Torque;
        c.value = asDouble(d["torque_nm"], r);
      } else {
        c.value = asDouble(r, r);
      }
    } catch (py::error_already_set& e) {
      throw controllers::ExternalControllerError(std::string("it raised ") + e.what());
    }
    return c;
  }

 private:
  static controllers::ExternalControllerError wrongReturn(const py::handle& r) {
    return controllers::ExternalControllerError("it returned " + py::repr(r).cast<std::string>() +
                                                ": expected a float (the current, A) or {\"torque_nm\": float}");
  }
  // A Python float, int or numpy scalar (anything with __float__ but bool and str).
  static double asDouble(const py::handle& v, const py::handle& whole) {
    if (PyBool_Check(v.ptr()) || PyUnicode_Check(v.ptr())) throw wrongReturn(whole);
    const double x = PyFloat_AsDouble(v.ptr());
    if (x == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw wrongReturn(whole);
    }
    return x;
  }
  PyObject* fn_;
  bool owned_ = false;
};

// What names a Python controller in place of controller.type: the plots' titles
// (RunResult::law_label) and a sweep's controller column.
const char* const kPythonControllerLabel = "Python controller";

// The one check of a controller= argument, as simulate and sweep word it.
void checkController(const py::object& controller) {
  if (!controller.is_none() && !PyCallable_Check(controller.ptr()))
    throw InputError("controller: expected a callable f(m) or None, found " + py::repr(controller).cast<std::string>());
}

// sweep(controller=f): each condition's own copy.deepcopy(f), made with the GIL
// taken on the worker thread about to run it, so that no two runs share a
// stateful controller. Both objects are held borrowed: the caller keeps them
// alive for the sweep, and the engine copies this function without the GIL.
std::function<std::shared_ptr<controllers::ExternalController>()> controllerCopies(PyObject* fn, PyObject* deepcopy) {
  return [fn, deepcopy]() -> std::shared_ptr<controllers::ExternalController> {
    py::gil_scoped_acquire gil;
    try {
      return PyController::owning(py::handle(deepcopy)(py::handle(fn)), gil);
    } catch (py::error_already_set& e) {
      throw controllers::ExternalControllerError(std::string("copy.deepcopy(controller) raised ") + e.what());
    }
  };
}

py::dict summaryDict(const api::SweepOutcome& o) {
  const sweeps::SweepSummary& s = o.summary;
  py::dict d;
  d["in_shard"] = s.in_shard, d["skipped"] = s.skipped, d["ran"] = s.ran;
  d["ok"] = s.ok, d["warned"] = s.warned, d["failed"] = s.failed, d["invalid"] = s.invalid;
  d["wall_s"] = s.wall_s;
  d["shard"] = py::make_tuple(o.shard.index + 1, o.shard.count);
  d["out"] = o.out_dir;
  return d;
}

}  // namespace

PYBIND11_MODULE(_mrknee, m) {
  m.doc() = "mrknee: a simulator of magnetorheological prosthetic knees (compiled core; import mrknee)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.attr("__doc__") =
      "Bad input (exit status 2 on the command line): an unknown key, a value of the wrong kind or out of its "
      "range, a file that cannot be read or parsed, an argument out of range. The message names the key (and for "
      "a file its path and line). A ValueError.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const std::invalid_argument& e) {  // the libraries' own checks (gait names, ...)
      input_error(e.what());
    }
  });

  py::class_<biomech::Scenario>(m, "Scenario",
                                "A scenario: a mapping of every key (`mrknee scenario keys`) to its value, in the key's unit. "
                                "The built-in default (the seed's bench test) unless loaded or given values.")
      .def(py::init([](const py::object& values) { return scenarioFrom(values); }), py::arg("values") = py::none(),
           "The built-in default scenario, with `values` (a mapping key: value, as dict(sc) gives) set over it.")
      .def_static(
          "load",
          [](const py::object& path) {
            return api::loadScenario(py::module_::import("os").attr("fspath")(path).cast<std::string>());
          },
          py::arg("path"), "A scenario file (str or os.PathLike) over the defaults; InputError names the file, line and key.")
      .def("__setitem__", [](biomech::Scenario& s, const std::string& key, const py::handle& value) { setKey(s, key, value); },
           "Set a key (in its unit), validated as `--set key=value` is; numpy values are taken as Python's.")
      .def("__getitem__", [](const biomech::Scenario& s, const std::string& key) { return asPython(keyOrThrow(key).get(s)); },
           "A key's value, in its unit.")
      .def(
          "get",
          [](const biomech::Scenario& s, const py::object& key, const py::object& fallback) -> py::object {
            const biomech::KeyDef* d = py::isinstance<py::str>(key) ? biomech::findKey(key.cast<std::string>()) : nullptr;
            return d ? asPython(d->get(s)) : fallback;
          },
          py::arg("key"), py::arg("default") = py::none(), "A key's value, or `default` for a name that is no key.")
      .def("__contains__",
           [](const biomech::Scenario&, const py::object& key) {
             return py::isinstance<py::str>(key) && biomech::findKey(key.cast<std::string>()) != nullptr;
           })
      .def("__len__", [](const biomech::Scenario&) { return biomech::scenarioKeys().size(); })
      .def("__iter__",
           [](const biomech::Scenario&) {
             py::list names;
             for (const biomech::KeyDef& d : biomech::scenarioKeys()) names.append(d.key);
             return py::iter(names);
           })
      .def("items",
           [](const biomech::Scenario& s) {
             py::list out;
             for (const biomech::KeyDef& d : biomech::scenarioKeys()) out.append(py::make_tuple(d.key, asPython(d.get(s))));
             return out;
           },
           "(key, value) for every key, in the table's order.")
      .def("values",
           [](const biomech::Scenario& s) {
             py::list out;
             for (const biomech::KeyDef& d : biomech::scenarioKeys()) out.append(asPython(d.get(s)));
             return out;
           },
           "Every key's value, in the table's order.")
      .def("__eq__",
           [](const biomech::Scenario& a, const py::object& other) -> py::object {
             if (!py::isinstance<biomech::Scenario>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             const auto& b = other.cast<const biomech::Scenario&>();
             for (const biomech::KeyDef& d : biomech::scenarioKeys())
               if (d.get(a) != d.get(b)) return py::bool_(false);
             return py::bool_(true);
           },
           py::is_operator())
      .def("__repr__",
           [](const biomech::Scenario& s) {
             const py::dict changed = changedKeys(s);
             return "mrknee.Scenario(" + (changed.empty() ? std::string() : py::repr(changed).cast<std::string>()) + ")";
           })
      .def("__copy__", [](const biomech::Scenario& s) { return biomech::Scenario(s); })
      .def("__deepcopy__", [](const biomech::Scenario& s, const py::object&) { return biomech::Scenario(s); }, py::arg("memo"))
      .def(py::pickle([](const biomech::Scenario& s) { return changedKeys(s); },
                      [](const py::dict& changed) { return scenarioFrom(changed); }))
      .def("to_yaml", &api::scenarioYaml, "The scenario as a scenario file (every key, with its help).")
      .def_static(
          "keys",
          []() {
            py::list out;
            for (const biomech::KeyDef& d : biomech::scenarioKeys()) out.append(d.key);
            return out;
          },
          "Every key's name, in the table's order (a mapping's keys: dict(sc) works).")
      .def_static(
          "key_info",
          []() {
            py::list out;
            for (const biomech::KeyDef& d : biomech::scenarioKeys()) {
              py::dict k;
              k["name"] = d.key;
              k["help"] = d.doc;  // with the unit in parentheses, as the key table writes it
              k["kind"] = kindName(d.kind);
              if (d.kind == biomech::KeyKind::Real || d.kind == biomech::KeyKind::Int) k["range"] = py::make_tuple(d.min, d.max);
              if (!d.choices.empty()) k["choices"] = d.choices;
              out.append(k);
            }
            return out;
          },
          "Every key as a dict: name, help (with unit), kind, range (real, int) or choices.");
  // A mutable mapping: no hash, as dict and list.
  m.attr("Scenario").attr("__hash__") = py::none();

  py::class_<api::Simulation>(m, "_Simulation")
      .def_property_readonly("complete", [](const api::Simulation& s) { return s.result.complete; })
      .def_property_readonly("failure", [](const api::Simulation& s) { return s.result.failure; })
      .def_property_readonly("timeseries", [](const api::Simulation& s) { return timeseriesColumns(s.result); })
      .def_property_readonly("metrics_json", [](const api::Simulation& s) { return api::metricsJson(s); })
      .def_property_readonly("run_json", [](const api::Simulation& s) { return api::runJson(s); })
      .def_property_readonly("scenario", [](const api::Simulation& s) { return s.scenario; })
      .def(
          "save",
          [](const api::Simulation& sim, const std::string& dir, bool overwrite, bool plots) {
            api::saveRun(sim, dir, overwrite, plots, "overwrite=True");
          },
          py::arg("dir"), py::arg("overwrite") = false, py::arg("plots") = true, py::call_guard<py::gil_scoped_release>(),
          "Write the run directory the command line writes.");

  m.def(
      "_simulate",
      [](const biomech::Scenario& s, const py::object& controller) {
        checkController(controller);
        PyObject* fn = controller.is_none() ? nullptr : controller.ptr();
        py::gil_scoped_release release;
        const api::PreparedScenario p = api::prepareScenario(s);
        if (!fn) return std::make_pair(api::simulate(p), p.warnings);
        return std::make_pair(api::simulate(p, std::make_shared<PyController>(fn), kPythonControllerLabel), p.warnings);
      },
      py::arg("scenario"), py::arg("controller") = py::none());

  // What a Python controller gets at each sample: controllers::Measurement's fields by their names.
  py::class_<actuators::BoucWenState>(m, "DamperState",
                                      "The Bouc-Wen damper's internal states (actuators/bouc_wen.h), zero for the other "
                                      "damper laws: the internal displacement y_mm and the evolutionary variable z_mm.")
      .def_readonly("y_mm", &actuators::BoucWenState::y_mm)
      .def_readonly("z_mm", &actuators::BoucWenState::z_mm);
  using controllers::Measurement;
  py::class_<Measurement>(m, "Measurement",
                          "What the controller knows at one sample (controllers/laws.h): SI units, angles in rad.")
      .def_readonly("t_s", &Measurement::t_s)
      .def_readonly("dt_s", &Measurement::dt_s)
      .def_readonly("gait_percent", &Measurement::gait_percent)
      .def_readonly("thigh_rad", &Measurement::thigh_rad)
      .def_readonly("thigh_d", &Measurement::thigh_d)
      .def_readonly("thigh_dd", &Measurement::thigh_dd)
      .def_readonly("knee_rad", &Measurement::knee_rad)
      .def_readonly("knee_d", &Measurement::knee_d)
      .def_readonly("shank_ref_rad", &Measurement::shank_ref_rad)
      .def_readonly("shank_ref_d", &Measurement::shank_ref_d)
      .def_readonly("shank_ref_dd", &Measurement::shank_ref_dd)
      .def_readonly("hip_ax", &Measurement::hip_ax)
      .def_readonly("hip_ay", &Measurement::hip_ay)
      .def_readonly("has_load", &Measurement::has_load)
      .def_readonly("pylon_axial_n", &Measurement::pylon_axial_n)
      .def_readonly("pylon_moment_nm", &Measurement::pylon_moment_nm)
      .def_readonly("body_weight_n", &Measurement::body_weight_n)
      .def_readonly("gait_event", &Measurement::gait_event)
      .def_readonly("damper_state", &Measurement::damper_state)
      .def_property_readonly("shank_rad", &Measurement::shank_rad)
      .def_property_readonly("shank_d", &Measurement::shank_d);

  m.def(
      "_sweep",
      [](api::SweepRequest r, const py::object& progress, const py::object& controller) {
        std::optional<PyProgress> p;
        if (!progress.is_none()) r.progress = *(p = PyProgress{progress.ptr()});
        checkController(controller);
        const py::object deepcopy = py::module_::import("copy").attr("deepcopy");
        if (!controller.is_none()) {
          r.controller = controllerCopies(controller.ptr(), deepcopy.ptr());
          r.controller_label = kPythonControllerLabel;
        }
        api::SweepOutcome out;
        try {
          py::gil_scoped_release release;
          out = api::sweep(r);
        } catch (const std::runtime_error&) {
          if (p && *p->raised) throw std::move(**p->raised);  // the callback's own exception
          throw;
        }
        return py::make_tuple(out.results_csv, summaryDict(out), out.summary.warnings);
      },
      py::arg("request"), py::arg("progress"), py::arg("controller") = py::none());
  py::class_<api::SweepRequest>(m, "_SweepRequest")
      .def(py::init<>())
      .def_readwrite("path", &api::SweepRequest::path)
      .def_readwrite("text", &api::SweepRequest::text)
      .def_readwrite("origin", &api::SweepRequest::origin)
      .def_readwrite("base_dir", &api::SweepRequest::base_dir)
      .def_readwrite("out_dir", &api::SweepRequest::out_dir)
      .def_readwrite("jobs", &api::SweepRequest::jobs)
      .def_readwrite("shard", &api::SweepRequest::shard)
      .def_readwrite("resume", &api::SweepRequest::resume)
      .def_readwrite("force", &api::SweepRequest::force)
      .def_readwrite("keep_runs", &api::SweepRequest::keep_runs)
      .def_readwrite("plots", &api::SweepRequest::plots)
      .def_readwrite("allow_large", &api::SweepRequest::allow_large)
      .def_readwrite("resume_option", &api::SweepRequest::resume_option)
      .def_readwrite("force_option", &api::SweepRequest::force_option)
      .def_readwrite("allow_large_option", &api::SweepRequest::allow_large_option);
  m.def(
      "_merge",
      [](const std::vector<std::string>& dirs, const std::string& out) {
        std::vector<std::string> warnings;
        sweeps::MergeSummary s;
        {
          py::gil_scoped_release release;
          s = sweeps::mergeShards(dirs, out, [&](const std::string& w) { warnings.push_back(w); });
        }
        return py::make_tuple(s.out_file, warnings);
      },
      py::arg("dirs"), py::arg("out"));

  m.def(
      "_gait",
      [](const std::string& name, double speed, double incline, bool extrapolate, double cycle, const Doubles& percent) {
        std::string warning;
        const biomech::ResolvedGait g = api::resolveGait({name, speed, incline, extrapolate, cycle}, &warning);
        std::vector<double> thigh, knee, shank;
        for (double pct : asVector(percent)) {
          const double p = pct / 100.0, th = g.curves.thigh_deg.value(p), kn = g.curves.knee_deg.value(p);
          thigh.push_back(th), knee.push_back(kn), shank.push_back(th - kn);
        }
        py::dict d;
        d["name"] = g.curves.name, d["stride_s"] = g.cycle_s;
        d["speed_mps"] = g.curves.speed_mps, d["incline_deg"] = g.curves.incline_deg;
        d["thigh_sagittal_deg"] = asArray(thigh), d["knee_flexion_deg"] = asArray(knee), d["shank_deg"] = asArray(shank);
        return py::make_tuple(d, warning);
      },
      py::arg("name"), py::arg("speed"), py::arg("incline"), py::arg("extrapolate"), py::arg("cycle"), py::arg("percent"));

  m.def(
      "_damper_forces",
      [](const biomech::Scenario& s, const Doubles& i, const Doubles& x, const Doubles& v) {
        std::vector<double> f;
        {
          py::gil_scoped_release release;
          f = api::damperForces(s, asVector(i), asVector(x), asVector(v));
        }
        return asArray(f);
      },
      py::arg("scenario"), py::arg("current_a"), py::arg("x_mm"), py::arg("v_mm_s"));
  m.def(
      "_damper_currents",
      [](const biomech::Scenario& s, const Doubles& f, const Doubles& x, const Doubles& v) {
        api::DamperCurrents c;
        {
          py::gil_scoped_release release;
          c = api::damperCurrents(s, asVector(f), asVector(x), asVector(v));
        }
        py::array_t<bool> reachable(static_cast<py::ssize_t>(c.reachable.size()));
        for (size_t k = 0; k < c.reachable.size(); ++k) reachable.mutable_at(k) = c.reachable[k];
        return py::make_tuple(asArray(c.current_a), reachable);
      },
      py::arg("scenario"), py::arg("force_n"), py::arg("x_mm"), py::arg("v_mm_s"));

  m.def(
      "_linkage",
      [](const biomech::Scenario& s, const Doubles& knee_deg) {
        const api::LinkageCurve c = api::linkageCurve(s, asVector(knee_deg));
        std::vector<double> l_mm, d_mm;
        for (size_t k = 0; k < c.knee_deg.size(); ++k) l_mm.push_back(c.length_m[k] * 1e3), d_mm.push_back(c.moment_arm_m[k] * 1e3);
        py::dict d;
        d["knee_deg"] = asArray(c.knee_deg), d["damper_length_mm"] = asArray(l_mm), d["moment_arm_mm"] = asArray(d_mm);
        return d;
      },
      py::arg("scenario"), py::arg("knee_deg"));
  auto comparison = [](const api::GeometryComparison& g) {
    return py::make_tuple(studies::geometrySummaryCsv(g.reports), studies::geometryCurvesCsv(g.reports), g.warnings);
  };
  m.def(
      "_geometry_file",
      [comparison](const std::string& path) {
        api::GeometryComparison g;
        {
          py::gil_scoped_release release;
          g = api::compareGeometry(path);
        }
        return comparison(g);
      },
      py::arg("path"));
  m.def(
      "_geometry_scenario",
      [comparison](const biomech::Scenario& s) {
        api::GeometryComparison g;
        {
          py::gil_scoped_release release;
          g = api::compareGeometry(s);
        }
        return comparison(g);
      },
      py::arg("scenario"));

  py::class_<api::RenderRequest>(m, "_RenderRequest")
      .def(py::init<>())
      .def_readwrite("at_percent", &api::RenderRequest::at_percent)
      .def_readwrite("strobe", &api::RenderRequest::strobe)
      .def_readwrite("from_percent", &api::RenderRequest::from_percent)
      .def_readwrite("to_percent", &api::RenderRequest::to_percent)
      .def_readwrite("cycle", &api::RenderRequest::cycle)
      .def_readwrite("width", &api::RenderRequest::width)
      .def_readwrite("height", &api::RenderRequest::height)
      .def_readwrite("samples", &api::RenderRequest::samples)
      .def_readwrite("view", &api::RenderRequest::view)
      .def_readwrite("background", &api::RenderRequest::background)
      .def_readwrite("overlay", &api::RenderRequest::overlay)
      .def_readwrite("ghost", &api::RenderRequest::ghost)
      .def_readwrite("markers", &api::RenderRequest::markers);
  m.def(
      "_render",
      [](const api::Simulation& sim, const api::RenderRequest& r) {
        viz::Image img;
        {
          py::gil_scoped_release release;
          img = api::render(sim, r);
        }
        py::array_t<uint8_t> out({img.height, img.width, 3});
        auto a = out.mutable_unchecked<3>();
        for (int y = 0; y < img.height; ++y)
          for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c) a(y, x, c) = img.rgba[(static_cast<size_t>(y) * img.width + x) * 4 + c];
        return out;
      },
      py::arg("simulation"), py::arg("request"));
}
