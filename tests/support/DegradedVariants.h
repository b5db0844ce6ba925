#pragma once
// The degraded-scan variants the cleaning figures are taken on (test_scan_cleaning,
// clean_eval; docs/cleaning.md): floor, turntable, flying pixels, objects,
// all of them, and extra noise to 1.2, 1.6 and 2.0 mm in all (the scans carry 0.7).
#include "phantom/ScanDegrader.h"
#include <vector>

namespace sf::test {

struct DegradedVariant {
  const char* name;
  DegradeOptions options;
};

inline std::vector<DegradedVariant> degradedVariants() {
  DegradeOptions floor;
  floor.floor = true;
  DegradeOptions turntable = floor;
  turntable.turntable = true;
  DegradeOptions outliers;
  outliers.outlierShare = 0.02;
  DegradeOptions objects;
  objects.column = objects.secondCluster = true;
  DegradeOptions all = turntable;
  all.outlierShare = 0.02;
  all.column = all.secondCluster = true;
  DegradeOptions noisy = floor;
  noisy.extraNoiseMm = 1.0;  // 0.7 on the scan: 1.22 in all
  noisy.addedNoiseMm = 1.22;
  DegradeOptions middle = turntable;
  middle.outlierShare = 0.02;
  middle.extraNoiseMm = 1.44;  // 1.6 in all
  middle.addedNoiseMm = 1.6;
  DegradeOptions noisiest = all;
  noisiest.extraNoiseMm = 1.87;  // 2.0 in all
  noisiest.addedNoiseMm = 2.0;
  return {{"none", {}},
          {"floor", floor},
          {"turntable", turntable},
          {"outliers 2%", outliers},
          {"column+cluster", objects},
          {"all", all},
          {"floor, noise 1.2", noisy},
          {"turntable, outliers, noise 1.6", middle},
          {"all, noise 2.0", noisiest}};
}

}  // namespace sf::test
