// Reference gait for any walking speed and incline, interpolated between measured conditions.
#pragma once

#include "gaits/gait_curves.h"

#include <string>

namespace mrknee::gaits {

// The conditions gaitFor() covers without extrapolation.
struct GaitForRange {
    double speed_min_mps, speed_max_mps;    // Camargo 2021 slow .. fast (0.86 .. 1.79 m/s)
    double incline_min_deg, incline_max_deg;  // Embry 2018 model, -10 .. +10 deg
};
GaitForRange gaitForRange();

// Thigh and knee curves and cycle time (stride_time_s) for walking at speed_mps on an incline of
// incline_deg (uphill +).
//
// Scheme (why: each source covers one axis, and interpolating Fourier coefficients linearly makes
// every sample a convex combination of the neighbouring conditions' samples, so no new extremes):
//  - speed: piecewise-linear interpolation of the Fourier coefficients between the Camargo 2021
//    adult level-ground gaits (0.86 / 1.16 / 1.79 m/s), the only adult level data with speeds in m/s
//    (Schwartz 2008 are children, Embry 2018 is a model in dimensionless stride length);
//  - cycle time: cadence (1 / stride time) interpolated linearly in speed between the same three
//    trials (Camargo README: 92 / 105 / 134 steps/min), stride = 1 / cadence; incline does not change it
//    (the Embry curves are at one stride length s = 1.33, so they carry no cadence information);
//  - incline: the Embry 2018 model curves at s = 1.33 (~1.0 m/s, inside the Camargo range) as
//    offsets E(r) - E(0), piecewise linear in r between -10, -5, -2.5, 0, 2.5, 5, 10 deg, added to the
//    speed curve. The offset isolates the incline effect from the Embry cohort's level gait (which
//    differs from Camargo's single subject); its dependence on speed is not known here and is ignored.
// At a Camargo speed and 0 deg the result's coefficients equal that built-in's (padded to equal length).
//
// Outside gaitForRange(): throws std::invalid_argument naming the range, unless extrapolate is true;
// then speed and incline are clamped to the range (curves, cycle time and the returned speed_mps /
// incline_deg are those of the clamped condition) and *warning (when given) says so. *warning is
// cleared otherwise. Non-finite inputs always throw.
GaitCurves gaitFor(double speed_mps, double incline_deg = 0.0, bool extrapolate = false,
                   std::string* warning = nullptr);

}  // namespace mrknee::gaits
