// The parts of the Python module `_mrknee` defined in their own files (python/module.cpp calls them).
#pragma once

#include <pybind11/pybind11.h>

// The Scenario class (python/scenario_binding.cpp).
void bindScenario(pybind11::module_& m);
// The gaits, damper laws, geometry and pictures (python/tools_binding.cpp).
void bindTools(pybind11::module_& m);
