#include "measure/PlateauSearch.h"
#include <cmath>
#include <vector>

namespace sf {

PlateauLevel plateauExtreme(const std::function<double(double)>& f, double low, double high,
                            double step, double tolerance, bool smallest) {
  // Every step from low, and high itself: a grid's last sample comes and
  // goes as low and high move, the end sample stays.
  if (!(high >= low)) return {};  // an empty range
  std::vector<double> t, v;
  for (double x = low; x < high; x += step) {
    t.push_back(x);
    v.push_back(f(x));
  }
  t.push_back(high);
  v.push_back(f(high));
  const double sign = smallest ? -1.0 : 1.0;
  long best = -1;
  for (size_t k = 0; k < v.size(); ++k)
    if (v[k] > 0 && (best < 0 || sign * v[k] > sign * v[size_t(best)])) best = long(k);
  if (best < 0) return {};
  auto within = [&](size_t k) { return v[k] > 0 && sign * (v[size_t(best)] - v[k]) <= tolerance; };
  size_t first = size_t(best), last = size_t(best);
  while (first > 0 && within(first - 1)) --first;
  while (last + 1 < v.size() && within(last + 1)) ++last;
  // The run's ends where the curve leaves the band, interpolated between
  // the last sample in it and the first outside: a sample entering the band
  // moves an end smoothly, not by a whole step (the same mesh written to a
  // file and read back, 1e-4 mm apart, gave wrists 0.1 mm apart).
  auto edge = [&](size_t in, size_t out) {
    if (!(v[out] > 0)) return t[in];  // no section beyond: the run ends at its last sample
    const double inside = tolerance - sign * (v[size_t(best)] - v[in]);   // >= 0
    const double outside = tolerance - sign * (v[size_t(best)] - v[out]);  // < 0
    return t[in] + inside / (inside - outside) * (t[out] - t[in]);
  };
  const double from = first > 0 ? edge(first, first - 1) : t[first];
  const double to = last + 1 < v.size() ? edge(last, last + 1) : t[last];
  const double centre = 0.5 * (from + to);
  return {centre, f(centre), v[size_t(best)]};
}

}  // namespace sf
