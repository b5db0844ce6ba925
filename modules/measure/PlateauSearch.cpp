#include "measure/PlateauSearch.h"
#include <cmath>
#include <vector>

namespace sf {

PlateauLevel plateauExtreme(const std::function<double(double)>& f, double low, double high,
                            double step, double tolerance, bool smallest) {
  std::vector<double> t, v;
  for (double x = low; x <= high + 1e-9; x += step) {
    t.push_back(x);
    v.push_back(f(x));
  }
  const double sign = smallest ? -1.0 : 1.0;
  long best = -1;
  for (size_t k = 0; k < v.size(); ++k)
    if (v[k] > 0 && (best < 0 || sign * v[k] > sign * v[size_t(best)])) best = long(k);
  if (best < 0) return {};
  auto within = [&](size_t k) { return v[k] > 0 && sign * (v[size_t(best)] - v[k]) <= tolerance; };
  size_t first = size_t(best), last = size_t(best);
  while (first > 0 && within(first - 1)) --first;
  while (last + 1 < v.size() && within(last + 1)) ++last;
  const double centre = 0.5 * (t[first] + t[last]);
  return {centre, f(centre), v[size_t(best)]};
}

}  // namespace sf
