#pragma once
// One Part per scan point, in the scan's point order.
#include "core/Types.h"
#include <vector>

namespace sf {

struct PartLabels {
  std::vector<uint8_t> labels;  // Part values 0..5

  std::array<size_t, kPartCount> counts() const {
    std::array<size_t, kPartCount> c{};
    for (uint8_t l : labels) if (l < kPartCount) ++c[l];
    return c;
  }
};

}  // namespace sf
