// The compiled half of the Python module `mrknee` (python/mrknee/__init__.py is
// the other): thin bindings over the library API (api/mrknee.h), so Python
// and the command line share one validation, one run and one set of outputs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>

#include "api/mrknee.h"
#include "biomech/errors.h"
#include "biomech/scenario_keys.h"
#include "cli/outputs.h"
#include "cli/scenario_yaml.h"

namespace py = pybind11;
using namespace mrknee;

namespace {

// A Python value as the text `--set key=TEXT` takes, so that the key table's
// parsing and messages are the command line's.
std::string asSetText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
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

// timeseries.csv as columns: numbers as float64 arrays, gait_event as a list of
// str. Parsed from the file's own text, so the columns equal the file's.
py::dict timeseriesColumns(const biomech::RunResult& r) {
  std::istringstream in(cli::timeseriesCsv(r));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::vector<double>> num(names.size());
  std::vector<std::vector<std::string>> text(names.size());
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c) {
      if (names[c] == "gait_event") text[c].push_back(cell);
      else num[c].push_back(std::stod(cell));
    }
  }
  py::dict out;
  for (size_t c = 0; c < names.size(); ++c) {
    if (names[c] == "gait_event") out[py::str(names[c])] = py::cast(text[c]);
    else out[py::str(names[c])] = py::array_t<double>(static_cast<py::ssize_t>(num[c].size()), num[c].data());
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_mrknee, m) {
  m.doc() = "mrknee: a simulator of magnetorheological prosthetic knees (compiled core; import mrknee)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const std::invalid_argument& e) {  // the libraries' own checks (gait names, ...)
      input_error(e.what());
    }
  });

  py::class_<biomech::Scenario>(m, "Scenario", "A scenario: the built-in default (the seed's bench test) unless loaded.")
      .def(py::init<>(), "The built-in default scenario.")
      .def_static("load", &cli::loadScenario, py::arg("path"),
                  "A scenario file over the defaults; InputError names the file, line and key.")
      .def("__setitem__",
           [](biomech::Scenario& s, const std::string& key, const py::handle& value) {
             keyOrThrow(key);
             cli::applySet(s, key + "=" + asSetText(value));
           },
           "Set a key (in its unit), validated as `--set key=value` is.")
      .def("__getitem__", [](const biomech::Scenario& s, const std::string& key) { return asPython(keyOrThrow(key).get(s)); },
           "A key's value, in its unit.")
      .def("to_yaml", &cli::scenarioToYaml, "The scenario as a scenario file (every key, with its help).")
      .def_static(
          "keys",
          []() {
            py::list out;
            for (const biomech::KeyDef& d : biomech::scenarioKeys()) {
              py::dict k;
              k["key"] = d.key;
              k["help"] = d.doc;  // with the unit in parentheses, as the key table writes it
              k["kind"] = kindName(d.kind);
              if (d.kind == biomech::KeyKind::Real || d.kind == biomech::KeyKind::Int) k["range"] = py::make_tuple(d.min, d.max);
              if (!d.choices.empty()) k["choices"] = d.choices;
              out.append(k);
            }
            return out;
          },
          "Every key: its name, help (with unit), kind, range or choices.");

  py::class_<api::Simulation>(m, "_Simulation")
      .def_property_readonly("complete", [](const api::Simulation& s) { return s.result.complete; })
      .def_property_readonly("failure", [](const api::Simulation& s) { return s.result.failure; })
      .def_property_readonly("timeseries", [](const api::Simulation& s) { return timeseriesColumns(s.result); })
      .def_property_readonly("metrics_json", [](const api::Simulation& s) { return cli::metricsJson(s.scenario, s.result); })
      .def_property_readonly("run_json", [](const api::Simulation& s) { return cli::runJson(s.result, s.start_utc); })
      .def_property_readonly("scenario", [](const api::Simulation& s) { return s.scenario; })
      .def("save", &api::saveRun, py::arg("dir"), py::arg("overwrite") = false, py::arg("plots") = true,
           py::call_guard<py::gil_scoped_release>(), "Write the run directory the command line writes.");

  m.def(
      "_simulate",
      [](const biomech::Scenario& s) {
        const api::PreparedScenario p = api::prepareScenario(s);
        return std::make_pair(api::simulate(p), p.warnings);
      },
      py::arg("scenario"), py::call_guard<py::gil_scoped_release>());
}
