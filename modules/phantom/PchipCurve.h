#pragma once
// Monotone piecewise cubic interpolation (Fritsch-Carlson): smooth, and it
// never overshoots the control values, so a profile's extremum stays at its
// control level (the phantom relies on that for bust and buttock levels).
#include <vector>

namespace sf {

class PchipCurve {
public:
  PchipCurve() = default;
  PchipCurve(std::vector<double> x, std::vector<double> y);  // x strictly increasing
  double operator()(double x) const;                          // clamped outside the range
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }

private:
  std::vector<double> x_, y_, slope_;
};

}  // namespace sf
