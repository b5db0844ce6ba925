#include "StudioOptions.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using sf::studio::StudioOptions;

TEST(StudioOptions, ParsesTheScriptedStart) {
  const StudioOptions o = StudioOptions::parse({"studio", "a.ply", "--project", "p.sfproj",
                                                "--run", "--view=contours", "--camera", "iso",
                                                "--window", "1600x1000", "--screenshot", "s.png",
                                                "--quit", "b.ply"});
  EXPECT_TRUE(o.error.isEmpty()) << o.error.toStdString();
  EXPECT_EQ(o.files, QStringList({"a.ply", "b.ply"}));
  EXPECT_EQ(o.project, "p.sfproj");
  EXPECT_TRUE(o.run);
  EXPECT_TRUE(o.quit);
  EXPECT_EQ(o.view, "contours");
  EXPECT_EQ(o.camera, "iso");
  EXPECT_EQ(o.windowSize, QSize(1600, 1000));
  EXPECT_EQ(o.screenshot, "s.png");
}

TEST(StudioOptions, RejectsBadUsageWithAReason) {
  EXPECT_TRUE(StudioOptions::parse({"studio", "--view", "pie"}).error.contains("--view"));
  EXPECT_TRUE(StudioOptions::parse({"studio", "--screenshot"}).error.contains("needs a value"));
  EXPECT_TRUE(StudioOptions::parse({"studio", "--frobnicate"}).error.contains("unknown option"));
  EXPECT_TRUE(StudioOptions::parse({"studio", "--window", "big"}).error.contains("--window"));
  EXPECT_TRUE(StudioOptions::parse({"studio", "--camera", "top"}).error.contains("--camera"));
  EXPECT_TRUE(StudioOptions::parse({"studio", "--size-chart", "c.csv"}).error.contains("needs --model"));
}

TEST(StudioOptions, ASizeChartIsGradedWithTheModel) {
  const StudioOptions o = StudioOptions::parse({"studio", "--model", "m.ply", "--size-chart", "chart.csv",
                                                "--camera", "side", "--figure", "f.png", "--quit"});
  EXPECT_TRUE(o.error.isEmpty()) << o.error.toStdString();
  EXPECT_EQ(o.model, "m.ply");
  EXPECT_EQ(o.sizeChart, "chart.csv");
  EXPECT_EQ(o.figure, "f.png");
  EXPECT_TRUE(StudioOptions::usage().contains("--size-chart"));
}

// `shapefactor-studio demo-output`: the demo's scans, its model, and run.
TEST(StudioOptions, AnOutputFolderOpensItsScansAndModel) {
  QTemporaryDir dir;
  ASSERT_TRUE(QDir(dir.path()).mkpath("scans"));
  for (const char* name : {"scans/b.scan.ply", "scans/a.scan.ply", "model.ply", "scans/notes.md"}) {
    QFile file(dir.filePath(name));
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  }
  const StudioOptions o = StudioOptions::parse({"studio", dir.path()});
  EXPECT_TRUE(o.error.isEmpty()) << o.error.toStdString();
  EXPECT_EQ(o.files, QStringList({dir.filePath("scans/a.scan.ply"), dir.filePath("scans/b.scan.ply")}));
  EXPECT_EQ(o.model, dir.filePath("model.ply"));
  EXPECT_TRUE(o.run);
  EXPECT_EQ(StudioOptions::parse({"studio", dir.path(), "--model", "m.ply"}).model, "m.ply");
}
