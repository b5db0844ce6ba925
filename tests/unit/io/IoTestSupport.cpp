#include "IoTestSupport.h"
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <unistd.h>

namespace sf::test {

TempDir::TempDir() {
  static int counter = 0;
  auto base = std::filesystem::temp_directory_path() /
              ("sf_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  path_ = base.string();
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::file(const std::string& name) const { return path_ + "/" + name; }

std::vector<Vec3> bodyPoints(size_t count, float scale) {
  std::mt19937 random(42);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<Vec3> points;
  points.reserve(count);
  for (size_t i = 0; i < count; ++i)
    points.emplace_back((unit(random) * 400 - 200) * scale, (unit(random) * 300 - 150) * scale,
                        unit(random) * 1700 * scale);
  points[0] = Vec3(-200, -150, 0) * scale;  // pin the extent to exactly 1700
  points[1] = Vec3(200, 150, 1700) * scale;
  return points;
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string expectError(const std::function<void()>& call, const std::string& path,
                        const std::string& fragment, ErrorKind kind) {
  try {
    call();
  } catch (const Error& e) {
    std::string message = e.message();
    EXPECT_EQ(static_cast<int>(e.kind()), static_cast<int>(kind)) << message;
    EXPECT_NE(message.find(std::filesystem::path(path).filename().string()), std::string::npos)
        << "message does not name the file: " << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an sf::Error: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no error thrown for " << path;
  return {};
}

io::ReadOptions smallMm() {
  io::ReadOptions opts;
  opts.minPoints = 3;
  opts.units = io::UnitsChoice::Millimetres;
  return opts;
}

}  // namespace sf::test
