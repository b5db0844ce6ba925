#include "io/AtomicFile.h"
#include "core/Error.h"
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace sf::io {
namespace {
constexpr size_t kFlushThreshold = 1 << 20;

std::string randomSuffix() {
  std::random_device device;
  std::uniform_int_distribution<unsigned> digits(0, 0xFFFFFF);
  char text[16];
  std::snprintf(text, sizeof text, "%06x", digits(device));
  return text;
}

std::string parentFolder(const std::string& target) {
  std::filesystem::path parent = std::filesystem::path(target).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

void syncFolder(const std::string& folder) {
  int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself already happened
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (target_.empty()) throwBadUsage("cannot write a file with an empty name");
  temp_ = target_ + ".tmp-" + std::to_string(::getpid()) + "-" + randomSuffix();
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error(ErrorKind::BadUsage,
                std::string("cannot create a file in '") + parentFolder(target_) + "': " + std::strerror(errno),
                target_, {}, "check that the output folder exists and is writable");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFile::fail(const std::string& reason) {
  int saved = errno;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temp_.c_str());
  committed_ = true;  // nothing left for the destructor to do
  throw Error(ErrorKind::Internal, reason + ": " + std::strerror(saved), target_, {},
              "the previous file, if any, is unchanged");
}

void AtomicFile::write(const void* data, size_t size) {
  if (committed_ || synced_) throw Error(ErrorKind::Internal, "write after sync or commit", target_);
  const char* bytes = static_cast<const char*>(data);
  // A large block (a body file's 5 MB) goes straight to the file: copying it
  // into the buffer first cost a copy and fresh pages as large.
  if (size >= kFlushThreshold) {
    flush();
    return writeAll(bytes, size);
  }
  buffer_.append(bytes, size);
  if (buffer_.size() >= kFlushThreshold) flush();
}

void AtomicFile::writeAll(const char* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    ssize_t n = ::write(fd_, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write");
    done += static_cast<size_t>(n);
  }
}

void AtomicFile::flush() {
  writeAll(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFile::sync() {
  if (committed_ || synced_) throw Error(ErrorKind::Internal, "sync after sync or commit", target_);
  flush();
  if (::fsync(fd_) != 0) fail("cannot flush to disk");
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail("cannot close");
  }
  fd_ = -1;
  synced_ = true;
}

void AtomicFile::commit() {
  if (committed_) throw Error(ErrorKind::Internal, "commit called twice", target_);
  if (!synced_) sync();
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot replace the file");
  committed_ = true;
  syncFolder(parentFolder(target_));
}

void writeTextAtomically(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

void ensureNotSameFile(const std::string& input, const std::string& output) {
  std::error_code error;
  if (std::filesystem::equivalent(input, output, error) && !error)
    throwBadUsage("the output '" + output + "' is the input file '" + input + "'",
                  "choose another output path; the input would be overwritten");
}

}  // namespace sf::io
