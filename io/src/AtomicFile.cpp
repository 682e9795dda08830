#include "stepgraph/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace {

std::string systemError(const std::string& what, const std::filesystem::path& path, int err) {
  return "cannot " + what + " " + path.string() + ": " + std::strerror(err);
}

// Closes the descriptor and removes the temporary file unless released (RAII clean-up on every
// error path).
class TempFile {
 public:
  TempFile(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) {
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);
    }
  }
  int fd() const { return fd_; }
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }
  void release() { released_ = true; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool released_ = false;
};

}  // namespace

void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec)
      throw std::runtime_error("cannot create folder " + parent.string() + ": " + ec.message());
  }
  // Same folder as the target so that rename() stays on one file system (atomic).
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error(systemError("create", tmp, errno));
  TempFile file(tmp, fd);
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(file.fd(), data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(systemError("write", tmp, errno));
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(file.fd()) != 0) throw std::runtime_error(systemError("flush", tmp, errno));
  if (file.close() != 0) throw std::runtime_error(systemError("close", tmp, errno));
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(systemError("rename " + tmp.string() + " to", path, errno));
  }
  file.release();
}

std::string readFileText(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ParseError(path.string(), 0, "is a folder, expected a file");
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ParseError(path.string(), 0, std::string("cannot open: ") + std::strerror(errno));
  // One allocation and one read for regular files (the parsers are fast enough that a
  // chunked copy would show up in profiles); the loop also handles pipes and short reads.
  std::string text;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) text.resize(static_cast<size_t>(size));
  const size_t got = std::fread(text.data(), 1, text.size(), f);
  if (got < text.size()) {
    text.resize(got);
  } else {
    char buffer[1 << 16];  // the file grew, or its size was unknown (a pipe)
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw ParseError(path.string(), 0, "read error");
  return text;
}

}  // namespace stepgraph::io
