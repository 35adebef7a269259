#ifndef RIDGELINE_CORE_ANGLES_H_
#define RIDGELINE_CORE_ANGLES_H_

#include <cmath>  // M_PI

namespace ridgeline {

// Degree/radian conversion: options and results are in degrees, the
// measures work in radians. Multiplying by these constants (rather than by
// M_PI / 180 inline) keeps every conversion rounding the same way.
inline constexpr double kRadPerDeg = M_PI / 180.0;
inline constexpr double kDegPerRad = 180.0 / M_PI;

constexpr double DegToRad(double degrees) { return degrees * kRadPerDeg; }
constexpr double RadToDeg(double radians) { return radians * kDegPerRad; }

// Are two nonnegative angles (or lengths) within a factor `ratio` of each
// other? The rules that ask whether one edge is "about" another's angle.
constexpr bool WithinFactor(double a, double b, double ratio) {
  return a <= ratio * b && b <= ratio * a;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_ANGLES_H_
