// Internal: the table written by mrknee_fit_gaits into builtin_gaits_data.cpp.
#pragma once

#include "gaits/gait_curves.h"

#include <vector>

namespace mrknee::gaits::detail {

// Built-in gaits, default first. A function-local static, so it is safe to use from other
// translation units' static initialisers.
const std::vector<GaitCurves>& builtinGaitTable();

}  // namespace mrknee::gaits::detail
