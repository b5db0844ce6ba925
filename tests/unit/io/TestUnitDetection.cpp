#include "IoTestSupport.h"
#include "io/PlyWriter.h"
#include "io/ScanReader.h"
#include "io/UnitDetection.h"
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::test;

TEST(UnitDetection, BodyHeightDecidesTheUnits) {
  EXPECT_EQ(io::detectUnits(bodyPoints(50)), Units::Millimetres);
  EXPECT_EQ(io::detectUnits(bodyPoints(50, 0.1f)), Units::Centimetres);  // 170
  EXPECT_EQ(io::detectUnits(bodyPoints(50, 0.001f)), Units::Metres);
  EXPECT_EQ(io::detectUnits(bodyPoints(50, 2300.0f / 1700.0f)), Units::Millimetres);  // tall person
  EXPECT_EQ(io::detectUnits(bodyPoints(50, 0.6f / 1700.0f)), Units::Metres);          // small child
}

TEST(UnitDetection, UnclearSizesAskForUnits) {
  for (float scale : {0.0001f, 0.01f, 0.2f, 10.0f}) {  // 0.17, 17, 340, 17000
    try {
      io::detectUnits(bodyPoints(50, scale));
      FAIL() << "no error for scale " << scale;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(e.message().find("--units"), std::string::npos) << e.message();
    }
  }
}

TEST(UnitDetection, ReadScanNamesTheFileAndExplicitUnitsSkipDetection) {
  TempDir dir;
  PointCloud cloud;
  cloud.points = bodyPoints(400, 0.01f);  // 17 units tall: no body unit
  io::writePly(dir.file("cm.ply"), cloud);
  expectError([&] { io::readScan(dir.file("cm.ply")); }, dir.file("cm.ply"), "--units");
  cloud.points = bodyPoints(400, 0.1f);  // 170 units tall: centimetres
  io::writePly(dir.file("cm.ply"), cloud);
  const PointCloud detected = io::readScan(dir.file("cm.ply"));
  EXPECT_EQ(detected.sourceUnits, Units::Centimetres);
  EXPECT_NEAR(detected.points[1].z(), 1700.0f, 0.5f);

  io::ReadOptions metres;
  metres.units = io::UnitsChoice::Metres;
  PointCloud asMetres = io::readScan(dir.file("cm.ply"), metres);
  EXPECT_EQ(asMetres.sourceUnits, Units::Metres);
  EXPECT_NEAR(asMetres.points[1].z(), 170000.0f, 0.5f);

  io::ReadOptions millimetres;
  millimetres.units = io::UnitsChoice::Millimetres;
  PointCloud asMm = io::readScan(dir.file("cm.ply"), millimetres);
  EXPECT_EQ(asMm.sourceUnits, Units::Millimetres);
  EXPECT_NEAR(asMm.points[1].z(), 170.0f, 1e-3f);
}

TEST(UnitDetection, ExplicitMillimetresOverrideAMetreSizedScan) {
  TempDir dir;
  PointCloud cloud;
  cloud.points = bodyPoints(400, 0.001f);
  io::writePly(dir.file("m.ply"), cloud);
  EXPECT_EQ(io::readScan(dir.file("m.ply")).sourceUnits, Units::Metres);
  io::ReadOptions millimetres;
  millimetres.units = io::UnitsChoice::Millimetres;
  PointCloud raw = io::readScan(dir.file("m.ply"), millimetres);
  EXPECT_NEAR(raw.points[1].z(), 1.7f, 1e-6f);
}
