#include "measure/FoldFinder.h"
#include <gtest/gtest.h>
#include <algorithm>

namespace {

// Front profile from z = 1200 down: receding under the breast at 45 deg until
// the fold at zFold, then straight down.
std::vector<sf::ProfileSample> foldProfile(double zFold) {
  std::vector<sf::ProfileSample> p;
  for (double z = 1200; z >= 1080; z -= 0.5)
    p.push_back({z, z > zFold ? -150 + (1200 - z) : -150 + (1200 - zFold)});
  return p;
}

}  // namespace

TEST(FoldFinder, FindsTheConcaveCorner) {
  const auto profile = foldProfile(1150);
  const auto k = sf::FoldFinder(8.0).find(profile);
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(profile[*k].z, 1150, 0.5);
  EXPECT_GT(sf::FoldFinder(8.0).bendAt(profile, *k), 0.7);  // ~45 deg
}

TEST(FoldFinder, OverhangIsResolvedJustBelowTheBreast) {
  // The breast front runs down to z = 1140, then the profile jumps back to the
  // chest wall: the fold level lies just below the breast.
  std::vector<sf::ProfileSample> p;
  for (double z = 1200; z >= 1080; z -= 0.5) p.push_back({z, z > 1140 ? -160.0 : -100.0});
  const auto k = sf::FoldFinder(8.0).find(p);
  ASSERT_TRUE(k.has_value());
  EXPECT_LE(p[*k].z, 1140);
  EXPECT_GE(p[*k].z, 1140 - 8);
}

TEST(FoldFinder, ConvexOrStraightProfilesHaveNoFold) {
  std::vector<sf::ProfileSample> straight, convex;
  for (double z = 1200; z >= 1100; z -= 0.5) {
    straight.push_back({z, -150.0});
    convex.push_back({z, -150 + 0.01 * (1150 - z) * (1150 - z)});  // a bump forwards
  }
  EXPECT_FALSE(sf::FoldFinder(8.0).find(straight).has_value());
  EXPECT_FALSE(sf::FoldFinder(8.0).find(convex).has_value());
}

TEST(FoldFinder, TheFoldIsWhereBothBreastsBend) {
  // A gentle fold at 1170 on both sides (slope 0.2 -> 0.1) and, on one side
  // only, a sharper kink at 1120 such as ring noise makes: the fold is the
  // bend the two profiles share.
  std::vector<sf::ProfileSample> left, right;
  for (double z = 1200; z >= 1080; z -= 0.5) {
    const double gentle = z > 1170 ? 0.2 * (1200 - z) : 6 + 0.1 * (1170 - z);
    right.push_back({z, -150 + gentle});
    const double kink = z <= 1130 ? 0.5 * (1130 - std::max(z, 1120.0)) : 0.0;  // recedes, then stops
    left.push_back({z, -150 + gentle + kink});
  }
  const sf::FoldFinder finder(8.0);
  const auto oneSide = finder.find(left);
  ASSERT_TRUE(oneSide.has_value());
  EXPECT_NEAR(left[*oneSide].z, 1120, 2.0) << "the kink alone wins on one profile";
  const auto both = finder.find(left, right);
  ASSERT_TRUE(both.has_value());
  EXPECT_NEAR(left[*both].z, 1170, 2.0);
}
