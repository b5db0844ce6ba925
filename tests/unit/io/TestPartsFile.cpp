#include "IoTestSupport.h"
#include "io/PartsFile.h"
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

TEST(PartsFile, RoundTripAndPopulationFile) {
  TempDir dir;
  std::vector<uint8_t> parts = {0, 1, 2, 3, 4, 5, 5, 1};
  io::writeParts(dir.file("s.parts"), parts);
  EXPECT_EQ(io::readParts(dir.file("s.parts"), parts.size()), parts);
  std::vector<uint8_t> truth = io::readParts(std::string(SF_SHARED_DATA_DIR) + "/population/f001.scan.parts", 150000);
  EXPECT_EQ(truth.size(), 150000u);
}

TEST(PartsFile, WrongSizeOrValuesAreRejected) {
  TempDir dir;
  io::writeParts(dir.file("s.parts"), {0, 1, 2});
  expectError([&] { io::readParts(dir.file("s.parts"), 4); }, dir.file("s.parts"), "has 3 bytes but the scan has 4");
  writeBytes(dir.file("bad.parts"), std::string("\x01\x09\x02", 3));
  expectError([&] { io::readParts(dir.file("bad.parts"), 3); }, dir.file("bad.parts"), "value 9 at point 1");
  expectError([&] { io::writeParts(dir.file("w.parts"), {0, 6}); }, dir.file("w.parts"), "not a body part",
              ErrorKind::BadUsage);
  expectError([&] { io::readParts(dir.file("none.parts"), 3); }, dir.file("none.parts"), "does not exist");
}
