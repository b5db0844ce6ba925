#pragma once
// Shared helpers for the io tests: a scratch folder, a body-sized cloud and a
// check that a call fails with BadInput naming the file.
#include "core/Error.h"
#include "core/PointCloud.h"
#include "io/ReadOptions.h"
#include <functional>
#include <string>

namespace sf::test {

// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
public:
  TempDir();
  ~TempDir();
  std::string file(const std::string& name) const;
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

// `count` points spread over a 400 x 300 x 1700 mm box (a standing body's
// size), deterministic; `scale` 0.001 gives the same body in metres.
std::vector<Vec3> bodyPoints(size_t count, float scale = 1.0f);

void writeBytes(const std::string& path, const std::string& bytes);
std::string readBytes(const std::string& path);

// Runs `call`, expects sf::Error of kind `kind` whose message contains the file
// name of `path` and `fragment`; returns the message.
std::string expectError(const std::function<void()>& call, const std::string& path,
                        const std::string& fragment, ErrorKind kind = ErrorKind::BadInput);

// Read options for the small hand-made files of the format tests: a few
// points, in mm.
io::ReadOptions smallMm();

}  // namespace sf::test
