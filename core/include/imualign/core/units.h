#pragma once
// Unit conversions used across the station. Core and the database keep raw
// units stated in names (_deg, _rad, _dps, _s, _hz); display units live in the UI.

#include <numbers>

namespace imualign::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kSecondsPerHour = 3600.0;
inline constexpr double kEarthRateDph = 15.041067;  // sidereal rotation of the Earth

constexpr double degToRad(double deg) { return deg * kRadPerDeg; }
constexpr double radToDeg(double rad) { return rad * kDegPerRad; }

// deg/s <-> deg/h
constexpr double dpsToDph(double dps) { return dps * kSecondsPerHour; }
constexpr double dphToDps(double dph) { return dph / kSecondsPerHour; }

// Angle random walk: deg/sqrt(h) <-> rate noise density deg/s/sqrt(Hz).
// N [deg/sqrt(h)] = N/60 [deg/sqrt(s)] = N/60 [deg/s/sqrt(Hz)].
constexpr double arwDegPerRtHourToDpsPerRtHz(double n) { return n / 60.0; }
constexpr double dpsPerRtHzToArwDegPerRtHour(double d) { return d * 60.0; }

}  // namespace imualign::units
