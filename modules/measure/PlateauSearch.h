#pragma once
// The level of an extreme of a sampled curve, taken at the centre of the run
// of samples within a tolerance of the extreme: where the curve is flat (the
// calf's maximum, the ankle's minimum) a single extreme sample jumps along the
// flat part with small changes of the shape, the centre of the flat part does
// not (docs/measurements.md).
#include <functional>

namespace sf {

struct PlateauLevel {
  double t = 0;      // the plateau's centre
  double value = 0;  // the curve there
  double extreme = 0;  // the extreme sample's value
};

// f sampled at low, low + step, ... and at high; smallest: minimum, else maximum.
// The run's ends are interpolated where f leaves the tolerance band, so the
// centre moves continuously with f except where a second extreme joins the run.
// Empty samples (f = 0, no section) are skipped. Returns value 0 when every
// sample is empty or high < low.
PlateauLevel plateauExtreme(const std::function<double(double)>& f, double low, double high,
                            double step, double tolerance, bool smallest);

}  // namespace sf
