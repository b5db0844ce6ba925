#pragma once
// All-or-nothing file writes: data goes to "<target>.tmp-<pid>-<random>" in the
// target's folder, is fsync'ed and renamed over the target on commit(). A
// failure at any point removes the temporary file, leaves an existing target
// untouched and throws sf::Error naming the target.
#include <cstddef>
#include <string>
#include <string_view>

namespace sf::io {

class AtomicFile {
public:
  // Creates the temporary file. Throws BadUsage if the folder does not exist
  // or is not writable.
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // without commit(): removes the temporary file
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends bytes (buffered). Throws Internal on a write error (disk full...).
  void write(const void* data, size_t size);
  void write(std::string_view text) { write(text.data(), text.size()); }
  // Flushes and fsyncs the temporary file: the slow half of commit(), which
  // may run while another file is written (then commit() only renames).
  void sync();
  // Flushes, fsyncs (unless sync() did), renames onto the target, fsyncs the folder.
  void commit();

  const std::string& target() const { return target_; }
  const std::string& tempPath() const { return temp_; }

private:
  void flush();
  void writeAll(const char* data, size_t size);
  [[noreturn]] void fail(const std::string& reason);

  std::string target_, temp_;
  std::string buffer_;
  int fd_ = -1;
  bool committed_ = false;
  bool synced_ = false;
};

// Writes `text` to `path` atomically (e.g. JSON reports).
void writeTextAtomically(const std::string& path, std::string_view text);

// Throws BadUsage if `output` names the same existing file as `input` (by
// std::filesystem::equivalent, so links and different spellings are caught).
void ensureNotSameFile(const std::string& input, const std::string& output);

}  // namespace sf::io
