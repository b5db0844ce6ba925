#pragma once
// The inframammary fold on the front profile of the sagittal section through
// the bust point: the sharpest concave bend below the bust point.
#include <optional>
#include <vector>

namespace sf {

struct ProfileSample {
  double z;  // height, mm (samples ordered from the bust point downwards)
  double y;  // most anterior y of the section at that height, mm
};

class FoldFinder {
public:
  // stencil: the bend at a sample is the turning angle between the chords to
  // the samples `stencil` mm above and below it; a few mm ignores mesh facets.
  // smoothing: half width (mm) of a moving average applied to y first; 0 for
  // exact mesh profiles, a few mm for noisy scan profiles.
  explicit FoldFinder(double stencil = 8.0, double smoothing = 0.0)
      : stencil_(stencil), smoothing_(smoothing) {}

  // Index of the sample with the sharpest concave bend (the profile turns
  // from receding backwards to running down or forwards); empty when the
  // profile has no concave bend at all.
  std::optional<size_t> find(const std::vector<ProfileSample>& profile) const;
  // The same over two profiles sampled at the same heights (the two breasts):
  // the sample where the smaller of their two bends is largest.
  std::optional<size_t> find(const std::vector<ProfileSample>& a,
                             const std::vector<ProfileSample>& b) const;

  // Signed turning angle (radians, > 0 concave) at sample k; 0 at the ends.
  double bendAt(const std::vector<ProfileSample>& profile, size_t k) const;

  // The profile with y averaged over +-smoothing mm (ends clamped).
  std::vector<ProfileSample> smoothed(const std::vector<ProfileSample>& profile) const;

private:
  double stencil_, smoothing_;
};

}  // namespace sf
