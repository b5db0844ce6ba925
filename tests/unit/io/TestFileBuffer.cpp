#include "IoTestSupport.h"
#include "io/FileBuffer.h"
#include "io/PlyReader.h"
#include "io/ScanReader.h"
#include <fcntl.h>
#include <future>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace sf;
using namespace sf::test;

// Regression (issue 6): open() on a FIFO with no writer blocked for ever, so
// `shapefactor process some.fifo.ply` hung instead of refusing the file.
TEST(FileBuffer, FifoIsRefusedWithoutBlocking) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.ply");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto reading = std::async(std::launch::async, [&] {
    try {
      io::readScan(fifo);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  });
  if (reading.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    ADD_FAILURE() << "readScan blocked on a FIFO";
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // unblocks the reader
    if (writer >= 0) ::close(writer);
  }
  const std::string message = reading.get();
  EXPECT_NE(message.find(fifo), std::string::npos) << message;
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
}

TEST(FileBuffer, FromMemoryParsesLikeAFile) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n1 2 3\n4 5 6\n";
  const io::FileBuffer buffer = io::FileBuffer::fromMemory(ply, "memory.ply");
  EXPECT_EQ(buffer.path(), "memory.ply");
  EXPECT_EQ(buffer.view(), ply);
  io::ReadOptions opts;
  const PointCloud cloud = io::parsePly(buffer, opts);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[1], Vec3(4, 5, 6));
  EXPECT_EQ(io::FileBuffer::fromMemory({}, "empty.ply").size(), 0u);
}
