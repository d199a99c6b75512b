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
#include "python/bindings.h"

namespace py = pybind11;
using namespace mrknee;

namespace {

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

  bindScenario(m);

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
          s = api::mergeSweeps(dirs, out, [&](const std::string& w) { warnings.push_back(w); });
        }
        return py::make_tuple(s.out_file, warnings);
      },
      py::arg("dirs"), py::arg("out"));

  bindTools(m);
}
