#pragma once

#include <cmath>

namespace gridsweep::api {

// Figures in the response and the exports are rounded so that their bytes
// are the same on every platform and a person can read them; adding 0.0
// turns -0 into 0.

/// To the nearest multiple of 1 / scale.
inline double rounded(double value, double scale) { return std::round(value * scale) / scale + 0.0; }

/// To the micrometre: far below any cell, so a rounded cell centre stays
/// inside its cell.
inline double round_metres(double value) { return rounded(value, 1e6); }

/// To the nanoradian, towards zero, so that pi stays inside the
/// [-3.14159265359, 3.14159265359] range VDA 5050 allows for theta.
inline double round_radians(double value) { return std::trunc(value * 1e9) / 1e9 + 0.0; }

/// Quaternion components, to 1e-9: the norm stays 1 within 1e-8.
inline double round_unit(double value) { return rounded(value, 1e9); }

/// Durations to the millisecond.
inline double round_seconds(double value) { return rounded(value, 1e3); }

}  // namespace gridsweep::api
