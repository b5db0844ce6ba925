#pragma once
// Writers refuse clouds whose arrays disagree, instead of writing a file that
// no reader accepts.
#include "core/PointCloud.h"
#include <string>

namespace sf::io {

// Throws BadUsage naming `path` (the file about to be written).
void checkWritable(const PointCloud& cloud, const std::string& path);

}  // namespace sf::io
