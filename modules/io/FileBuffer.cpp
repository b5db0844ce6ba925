#include "io/FileBuffer.h"
#include "core/Error.h"
#include "io/PageFaults.h"
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace sf::io {
namespace {
struct FdCloser {
  int fd;
  ~FdCloser() { if (fd >= 0) ::close(fd); }
};

void readAll(int fd, char* out, size_t size, const std::string& path) {
  size_t done = 0;
  while (done < size) {
    ssize_t got = ::read(fd, out + done, size - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throwBadInput(path, std::string("cannot read file: ") + std::strerror(errno));
    if (got == 0) throwBadInput(path, "file shrank while being read");
    done += static_cast<size_t>(got);
  }
}
}  // namespace

FileBuffer::FileBuffer(FileBuffer&& other) noexcept
    : path_(std::move(other.path_)), data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)), mapped_(other.mapped_) {}

FileBuffer& FileBuffer::operator=(FileBuffer&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    mapped_ = other.mapped_;
  }
  return *this;
}

FileBuffer::~FileBuffer() { release(); }

void FileBuffer::release() {
  if (!data_) return;
  if (mapped_) ::munmap(data_, size_);
  else delete[] data_;
  data_ = nullptr;
}

FileBuffer FileBuffer::load(const std::string& path) {
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever;
  // it is refused below as not a regular file. Reads of regular files ignore it.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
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
  void* map = ::mmap(nullptr, buffer.size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  if (map != MAP_FAILED) {
    buffer.data_ = static_cast<char*>(map);
    buffer.mapped_ = true;
    return buffer;
  }
  buffer.data_ = new char[buffer.size_];  // uninitialised on purpose: read() fills it
  prefaultForWrite(buffer.data_, buffer.size_);
  readAll(fd, buffer.data_, buffer.size_, path);
  return buffer;
}

FileBuffer FileBuffer::fromMemory(std::string_view bytes, const std::string& name) {
  FileBuffer buffer;
  buffer.path_ = name;
  buffer.size_ = bytes.size();
  buffer.data_ = new char[bytes.size() > 0 ? bytes.size() : 1];
  if (!bytes.empty()) std::memcpy(buffer.data_, bytes.data(), bytes.size());
  return buffer;
}

}  // namespace sf::io
