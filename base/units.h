// Angle units: the library computes in radians (SI), files and keys speak
// degrees (`_deg`). One pair of names for the one conversion, so that a line
// copied between files cannot flip it (issue 24: a `kDeg` meant pi/180 in some
// files and 180/pi in others).
#pragma once

#include <cmath>

namespace mrknee {

// radians = degrees * kRadPerDeg
inline constexpr double kRadPerDeg = M_PI / 180.0;
// degrees = radians * kDegPerRad
inline constexpr double kDegPerRad = 180.0 / M_PI;

}  // namespace mrknee
