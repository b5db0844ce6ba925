// `shapefactor render` through the real binary: its drawing half is a library
// the command opens on first use (app/cli/CommandRender.cpp), so this checks
// that the binary finds it and draws what it was asked to.
#include "CliRunner.h"
#include "io/PlyWriter.h"
#include "render/ImageCompare.h"
#include "render/RgbaImage.h"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>

namespace {

// A cylinder of radius 150 mm and 1600 mm high standing on z = 0 (a stand-in
// for a body mesh; mesh files need a scan's few hundred points).
sf::PointCloud cylinder() {
  constexpr int kAround = 48, kLevels = 20;
  sf::PointCloud mesh;
  for (int l = 0; l < kLevels; ++l)
    for (int a = 0; a < kAround; ++a) {
      const float t = 2.f * float(M_PI) * float(a) / kAround;
      mesh.points.emplace_back(150.f * std::cos(t), 150.f * std::sin(t), 1600.f * float(l) / (kLevels - 1));
    }
  for (int l = 0; l + 1 < kLevels; ++l)
    for (int a = 0; a < kAround; ++a) {
      const int i = l * kAround + a, j = l * kAround + (a + 1) % kAround;
      mesh.faces.push_back({i, j, j + kAround});
      mesh.faces.push_back({i, j + kAround, i + kAround});
    }
  return mesh;
}

TEST(RenderCommand, DrawsAMeshFigureThroughItsLibrary) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sf-render-command";
  std::filesystem::create_directories(dir);
  const std::string mesh = (dir / "cylinder.ply").string(), png = (dir / "cylinder.png").string();
  std::filesystem::remove(png);
  sf::io::writePly(mesh, cylinder());
  const sf::test::CliResult r = sf::test::runCli(
      {"render", QString::fromStdString(mesh), "--view", "heatmap", "--field", "height", "--png",
       QString::fromStdString(png), "--size", "200x300"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const sf::render::RgbaImage image = sf::render::readPng(png);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 300);
  // The cylinder stands in the middle of a white figure: a fair share is drawn.
  EXPECT_GT(sf::render::foregroundShare(image, {255, 255, 255}), 0.05);
}

}  // namespace
