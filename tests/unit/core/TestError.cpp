#include "core/Error.h"
#include <gtest/gtest.h>

TEST(Error, MessageNamesFileStepReasonAndHint) {
  sf::Error e(sf::ErrorKind::BadInput, "header declares 10 points, file holds 3", "a.ply",
              "load", "re-export the scan");
  EXPECT_EQ(e.message(), "a.ply: load: header declares 10 points, file holds 3 (re-export the scan)");
  EXPECT_EQ(e.exitCode(), 3);
}

TEST(Error, ExitCodesFollowTheContract) {
  EXPECT_EQ(sf::Error(sf::ErrorKind::BadUsage, "x").exitCode(), 2);
  EXPECT_EQ(sf::Error(sf::ErrorKind::BadInput, "x").exitCode(), 3);
  EXPECT_EQ(sf::Error(sf::ErrorKind::Internal, "x").exitCode(), 1);
}

TEST(Error, WithFileKeepsKindAndReason) {
  sf::Error e = sf::Error(sf::ErrorKind::BadInput, "truncated").withFile("b.stl");
  EXPECT_EQ(e.file(), "b.stl");
  EXPECT_EQ(e.reason(), "truncated");
  EXPECT_EQ(e.message(), "b.stl: truncated");
}
