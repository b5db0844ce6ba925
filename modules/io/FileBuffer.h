#pragma once
// A whole file read into memory once: parsers work on one contiguous block,
// which is what makes the binary readers a few memcpy calls.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace sf::io {

class FileBuffer {
public:
  // Throws BadInput naming the file if it is missing, not a regular file,
  // unreadable or empty.
  static FileBuffer load(const std::string& path);

  const char* data() const { return data_.get(); }
  size_t size() const { return size_; }
  std::string_view view() const { return {data_.get(), size_}; }
  const std::string& path() const { return path_; }

private:
  std::string path_;
  std::unique_ptr<char[]> data_;
  size_t size_ = 0;
};

}  // namespace sf::io
