#include "io/FileBuffer.h"
#include "core/Error.h"
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sf::io {
namespace {
struct FdCloser {
  int fd;
  ~FdCloser() { if (fd >= 0) ::close(fd); }
};
}  // namespace

FileBuffer FileBuffer::load(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throwBadInput(path, "file does not exist");
    throwBadInput(path, std::string("cannot open file: ") + std::strerror(errno));
  }
  FdCloser closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) throwBadInput(path, std::string("cannot stat file: ") + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) throwBadInput(path, "not a regular file");
  if (info.st_size == 0) throwBadInput(path, "file is empty");

  FileBuffer buffer;
  buffer.path_ = path;
  buffer.size_ = static_cast<size_t>(info.st_size);
  buffer.data_.reset(new char[buffer.size_]);  // uninitialised on purpose: read() fills it
  size_t done = 0;
  while (done < buffer.size_) {
    ssize_t got = ::read(fd, buffer.data_.get() + done, buffer.size_ - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throwBadInput(path, std::string("cannot read file: ") + std::strerror(errno));
    if (got == 0) throwBadInput(path, "file shrank while being read");
    done += static_cast<size_t>(got);
  }
  return buffer;
}

}  // namespace sf::io
