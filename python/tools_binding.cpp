// The Python module's pure functions (python/module.cpp binds the rest): the
// gaits, the damper laws, the linkage and the geometry comparison, and the
// pictures of a run, each over its api/ function, numpy arrays in and out.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "api/mrknee.h"
#include "python/bindings.h"

namespace py = pybind11;
using namespace mrknee;

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> asVector(const Doubles& a) { return std::vector<double>(a.data(), a.data() + a.size()); }

py::array_t<double> asArray(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

}  // namespace

void bindTools(py::module_& m) {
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
    return py::make_tuple(api::geometrySummaryCsv(g), api::geometryCurvesCsv(g), g.warnings);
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
