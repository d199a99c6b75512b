// The Python module's Scenario (python/module.cpp binds the rest): a mapping of
// every scenario key to its value, set and read through the key table and
// --set's parsing (api/keys.h, api::applySet), so that Python's values are
// checked and reported as the command line's.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "api/keys.h"
#include "api/mrknee.h"
#include "base/errors.h"
#include "python/bindings.h"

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
  if (const biomech::KeyDef* d = api::findKey(key)) return *d;
  const std::string hint = api::closestKey(key);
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
  for (const biomech::KeyDef& k : api::scenarioKeys())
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

}  // namespace

void bindScenario(py::module_& m) {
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
            const biomech::KeyDef* d = py::isinstance<py::str>(key) ? api::findKey(key.cast<std::string>()) : nullptr;
            return d ? asPython(d->get(s)) : fallback;
          },
          py::arg("key"), py::arg("default") = py::none(), "A key's value, or `default` for a name that is no key.")
      .def("__contains__",
           [](const biomech::Scenario&, const py::object& key) {
             return py::isinstance<py::str>(key) && api::findKey(key.cast<std::string>()) != nullptr;
           })
      .def("__len__", [](const biomech::Scenario&) { return api::scenarioKeys().size(); })
      .def("__iter__",
           [](const biomech::Scenario&) {
             py::list names;
             for (const biomech::KeyDef& d : api::scenarioKeys()) names.append(d.key);
             return py::iter(names);
           })
      .def("items",
           [](const biomech::Scenario& s) {
             py::list out;
             for (const biomech::KeyDef& d : api::scenarioKeys()) out.append(py::make_tuple(d.key, asPython(d.get(s))));
             return out;
           },
           "(key, value) for every key, in the table's order.")
      .def("values",
           [](const biomech::Scenario& s) {
             py::list out;
             for (const biomech::KeyDef& d : api::scenarioKeys()) out.append(asPython(d.get(s)));
             return out;
           },
           "Every key's value, in the table's order.")
      .def("__eq__",
           [](const biomech::Scenario& a, const py::object& other) -> py::object {
             if (!py::isinstance<biomech::Scenario>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             const auto& b = other.cast<const biomech::Scenario&>();
             for (const biomech::KeyDef& d : api::scenarioKeys())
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
            for (const biomech::KeyDef& d : api::scenarioKeys()) out.append(d.key);
            return out;
          },
          "Every key's name, in the table's order (a mapping's keys: dict(sc) works).")
      .def_static(
          "key_info",
          []() {
            py::list out;
            for (const biomech::KeyDef& d : api::scenarioKeys()) {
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

}
