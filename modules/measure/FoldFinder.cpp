#include "measure/FoldFinder.h"
#include <algorithm>
#include <cmath>

namespace sf {

double FoldFinder::bendAt(const std::vector<ProfileSample>& profile, size_t k) const {
  if (profile.size() < 3) return 0.0;
  const double step = std::abs(profile[1].z - profile[0].z);
  const size_t w = std::max<size_t>(1, size_t(std::lround(stencil_ / std::max(step, 1e-9))));
  if (k < w || k + w >= profile.size()) return 0.0;
  const ProfileSample& above = profile[k - w];
  const ProfileSample& here = profile[k];
  const ProfileSample& below = profile[k + w];
  // Chords in the (y, z) plane, walking downwards.
  const double ay = here.y - above.y, az = here.z - above.z;
  const double by = below.y - here.y, bz = below.z - here.z;
  // Receding (y growing) then turning to run down or forwards is concave seen
  // from the front; walking down (az, bz < 0) that is a negative cross product.
  const double cross = ay * bz - az * by;
  const double dot = ay * by + az * bz;
  return -std::atan2(cross, dot);
}

std::vector<ProfileSample> FoldFinder::smoothed(const std::vector<ProfileSample>& profile) const {
  if (smoothing_ <= 0 || profile.size() < 2) return profile;
  const double step = std::max(std::abs(profile[1].z - profile[0].z), 1e-9);
  const long w = std::lround(smoothing_ / step), n = long(profile.size());
  std::vector<ProfileSample> out = profile;
  for (long k = 0; k < n; ++k) {
    double sum = 0;
    for (long d = -w; d <= w; ++d) sum += profile[std::clamp(k + d, 0L, n - 1)].y;
    out[k].y = sum / double(2 * w + 1);
  }
  return out;
}

std::optional<size_t> FoldFinder::find(const std::vector<ProfileSample>& profile) const {
  return find(profile, profile);
}

std::optional<size_t> FoldFinder::find(const std::vector<ProfileSample>& rawA,
                                       const std::vector<ProfileSample>& rawB) const {
  const std::vector<ProfileSample> a = smoothed(rawA), b = smoothed(rawB);
  std::optional<size_t> best;
  double bestBend = 0.0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const double bend = std::min(bendAt(a, k), bendAt(b, k));
    if (bend > bestBend) {
      bestBend = bend;
      best = k;
    }
  }
  return best;
}

}  // namespace sf
