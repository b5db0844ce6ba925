#pragma once
// A whole file in memory at once: parsers work on one contiguous block, which
// is what makes the binary readers a few memcpy calls. The file is mapped
// (mmap, pre-populated) rather than copied: on virtual machines fresh memory
// is expensive to touch, while the page cache is already there.
#include <cstddef>
#include <string>
#include <string_view>

namespace sf::io {

class FileBuffer {
public:
  // Throws BadInput naming the file if it is missing, not a regular file,
  // unreadable or empty.
  static FileBuffer load(const std::string& path);
  // A copy of `bytes` (not NUL-terminated, like a mapped file) that parsers
  // see as the file `name`: parsing from memory (fuzzers, tests).
  static FileBuffer fromMemory(std::string_view bytes, const std::string& name);

  FileBuffer() = default;
  FileBuffer(FileBuffer&& other) noexcept;
  FileBuffer& operator=(FileBuffer&& other) noexcept;
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer();

  const char* data() const { return data_; }
  size_t size() const { return size_; }
  std::string_view view() const { return {data_, size_}; }
  const std::string& path() const { return path_; }

private:
  void release();

  std::string path_;
  char* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;  // else owned with new[] (read() fallback)
};

}  // namespace sf::io
