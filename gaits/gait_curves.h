// Reference joint-angle curves of one gait, and the built-in library of them.
#pragma once

#include "gaits/fourier.h"

#include <functional>
#include <string>
#include <vector>

namespace mrknee::gaits {

// Sagittal kinematics of one leg over one stride, as Fourier series in phase p = gait_percent/100
// (p = 0 is heel strike of that leg; for the stair gaits its estimated, fore/mid-foot, contact). Degrees.
struct GaitCurves {
    std::string name;         // e.g. "camargo2021-normal"
    std::string source;       // short label for tables, e.g. "Camargo 2021"
    std::string description;  // what was measured, and its caveats
    std::string citation;
    std::string licence;
    double stride_time_s = 0.0;  // measured stride (heel strike to heel strike of one leg)
    double speed_mps = 0.0;      // measured walking speed (how it was obtained: see description); 0 = none known
    double incline_deg = 0.0;    // walking surface incline, uphill positive (0 = level ground)
    FourierSeries thigh_deg;     // thigh angle from the downward vertical, forward positive
    FourierSeries knee_deg;      // knee flexion, positive flexed
};

inline constexpr const char* kDefaultGaitName = "camargo2021-normal";

// Built-in gaits, fitted from measured data by gaits/tools/fit_builtin_gaits.cpp.
// Throws std::invalid_argument (listing the valid names) for an unknown name.
const GaitCurves& builtinGait(const std::string& name = kDefaultGaitName);
std::vector<std::string> builtinGaitNames();  // default first
// The same gaits as references, in the same order, e.g. to print a table of name, source,
// speed_mps, incline_deg and stride_time_s. The references stay valid for the program's lifetime.
std::vector<std::reference_wrapper<const GaitCurves>> builtinGaits();

}  // namespace mrknee::gaits
