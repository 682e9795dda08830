// The atomic writer, the output-set writer and the guarded reader (AtomicFile.h).
#include "stepgraph/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace fs = std::filesystem;

namespace {

std::string systemError(const std::string& what, const fs::path& path, int err) {
  return "cannot " + what + " " + path.string() + ": " + std::strerror(err);
}

// Closes a file descriptor on every path out of a scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// What a non-regular file is, for messages ("a character device").
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

// fsync of a folder makes a rename in it durable. File systems that cannot (EINVAL) are fine:
// the rename itself is still atomic.
void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err == EIO) throw OutputError(systemError("flush the folder", folder, err));
}

// The file a destination replaces: itself, or what its symbolic links resolve to. Records the
// mode and owner of an existing target.
struct Target {
  fs::path path;
  bool exists = false;
  struct stat status {};
};

Target resolveTarget(const fs::path& destination) {
  Target t;
  t.path = destination;
  struct stat link {};
  if (::lstat(destination.c_str(), &link) != 0) {
    if (errno == ENOENT) return t;  // a new file
    throw OutputError(systemError("examine", destination, errno));
  }
  if (S_ISLNK(link.st_mode)) {
    std::error_code ec;
    const fs::path resolved = fs::canonical(destination, ec);
    if (ec) {
      std::error_code ignored;
      const fs::path points = fs::read_symlink(destination, ignored);
      throw OutputError(destination.string() + ": is a symbolic link to " + points.string() +
                        ", which does not resolve to a file (" + ec.message() +
                        "): refusing to write through it");
    }
    t.path = resolved;
  }
  if (::stat(t.path.c_str(), &t.status) != 0) {
    if (errno == ENOENT) return t;
    throw OutputError(systemError("examine", t.path, errno));
  }
  if (!S_ISREG(t.status.st_mode)) {
    throw OutputError(destination.string() + ": is " + kindOf(t.status.st_mode) +
                      ", not a regular file: refusing to replace it (outputs are written to a "
                      "temporary file and renamed over the destination)");
  }
  t.exists = true;
  return t;
}

// 64-bit FNV-1a: simple, dependency-free and plenty to tell two output sets apart (it guards
// against mix-ups, not against an attacker).
std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

// A file of an output set replaced on its own (the studio's "Save table" into an analyze
// folder) ends the set: its manifest would otherwise call the new file a mix-up.
void leaveOutputSet(const fs::path& file) {
  const fs::path manifestPath = file.parent_path() / kOutputSetManifest;
  std::error_code ec;
  if (file.filename() == kOutputSetManifest || !fs::is_regular_file(manifestPath, ec)) return;
  try {
    const nlohmann::json manifest = nlohmann::json::parse(readFileText(manifestPath));
    for (const auto& entry : manifest.at("files")) {
      if (entry.value("name", std::string()) == file.filename().string()) {
        fs::remove(manifestPath, ec);
        return;
      }
    }
  } catch (const std::exception&) {
    // An unreadable manifest is reported by its readers (checkOutputSetMember), not here.
  }
}

}  // namespace

AtomicFile::AtomicFile(const fs::path& destination) : destination_(destination) {
  if (destination.empty()) throw OutputError("empty output path");
  const fs::path parent = destination.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw OutputError("cannot create folder " + parent.string() + ": " + ec.message());
  }
  const Target t = resolveTarget(destination);
  target_ = t.path;
  if (t.exists) {
    keepMode_ = true;
    mode_ = static_cast<unsigned>(t.status.st_mode & 07777);
    owner_ = static_cast<unsigned>(t.status.st_uid);
    group_ = static_cast<unsigned>(t.status.st_gid);
  }
  // Same folder as the target so that rename() stays on one file system (atomic); hidden, and
  // with the target's extension (exporters pick their format from it).
  static std::atomic<unsigned> counter{0};
  const fs::path folder = target_.parent_path();
  temporary_ = folder / ("." + target_.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                         "-" + std::to_string(counter++) + target_.extension().string());
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) throw OutputError(systemError("create", temporary_, errno));
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0) throw OutputError(temporary_.string() + ": already finished");
  const char* data = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw OutputError(systemError("write", destination_, errno));
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
}

void AtomicFile::finish() {
  if (finished_) return;
  if (fd_ >= 0) {
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) throw OutputError(systemError("close", temporary_, errno));
  }
  // Reopened by path: a library may have written the file itself (and even replaced it).
  const Descriptor file(::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC));
  const int fd = file.get();
  if (fd < 0) throw OutputError(systemError("reopen", temporary_, errno));
  if (keepMode_) {
    // The owner first: chown clears set-id bits, which the mode then restores. Unprivileged
    // processes cannot give a file away; the new file then keeps their own owner.
    if (::fchown(fd, static_cast<uid_t>(owner_), static_cast<gid_t>(group_)) != 0 &&
        errno != EPERM) {
      throw OutputError(systemError("set the owner of", temporary_, errno));
    }
    if (::fchmod(fd, static_cast<mode_t>(mode_)) != 0) {
      throw OutputError(systemError("set the mode of", temporary_, errno));
    }
  }
  if (::fsync(fd) != 0) throw OutputError(systemError("flush", destination_, errno));
  finished_ = true;
}

void AtomicFile::commit() {
  if (committed_) return;
  finish();
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw OutputError(systemError("rename " + temporary_.string() + " to", target_, errno));
  }
  committed_ = true;
  syncFolder(target_.parent_path());
}

void writeFileAtomic(const fs::path& path, std::string_view content) {
  AtomicFile file(path);
  file.write(content);
  file.commit();
  leaveOutputSet(file.target());
}

OutputFile OutputFile::bytes(std::string name, std::string content) {
  auto shared = std::make_shared<const std::string>(std::move(content));
  return {std::move(name), [shared](AtomicFile& f) { f.write(*shared); }};
}

std::string outputHash(std::string_view content) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(content)));
  return hex;
}

void writeFileSet(const fs::path& dir, const std::vector<OutputFile>& files,
                  const std::vector<fs::path>& inputs) {
  std::set<std::string> names;
  std::vector<NamedPath> outputs;
  for (const OutputFile& f : files) {
    const fs::path name(f.name);
    if (f.name.empty() || name.has_parent_path() || f.name == "." || f.name == ".." ||
        f.name == kOutputSetManifest || !names.insert(f.name).second) {
      throw OutputError(dir.string() + ": invalid or repeated output name '" + f.name + "'");
    }
    outputs.push_back({"output", dir / f.name});
  }
  outputs.push_back({"output", dir / kOutputSetManifest});
  refuseOverwritingInputs(outputs, inputs);
  // Stage everything: a failure here (a full disk, a refused destination) removes the
  // temporary files and leaves every file of the previous set as it was.
  std::vector<std::unique_ptr<AtomicFile>> staged;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const OutputFile& f : files) {
    staged.push_back(std::make_unique<AtomicFile>(dir / f.name));
    AtomicFile& file = *staged.back();
    f.write(file);
    file.finish();
    const std::string content = readFileText(file.temporaryPath());
    list.push_back({{"name", f.name}, {"bytes", content.size()}, {"hash", outputHash(content)}});
  }
  const nlohmann::ordered_json manifest = {
      {"schema", kOutputSetSchema}, {"hash", "fnv1a64"}, {"files", std::move(list)}};
  AtomicFile manifestFile(dir / kOutputSetManifest);
  manifestFile.write(manifest.dump(1) + "\n");
  manifestFile.finish();
  // Then publish: renames need no space, and the manifest goes last, so a crash between two
  // renames leaves a set that checkOutputSetMember reports as mixed.
  for (const auto& file : staged) file->commit();
  manifestFile.commit();
}

void checkOutputSetMember(const fs::path& file, std::string_view content) {
  const fs::path manifestPath = file.parent_path() / kOutputSetManifest;
  std::error_code ec;
  if (!fs::exists(manifestPath, ec)) return;
  const std::string text = readFileText(manifestPath);
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(manifestPath.string(), 0,
                     std::string("not a valid output-set manifest (") + e.what() +
                         "): re-run the command that wrote the folder, or delete the file");
  }
  const auto files = manifest.find("files");
  if (!manifest.is_object() || files == manifest.end() || !files->is_array()) {
    throw ParseError(
        manifestPath.string(), 0,
        "expected an object with a \"files\" array (schema " + std::string(kOutputSetSchema) + ")");
  }
  const std::string name = file.filename().string();
  for (const auto& entry : *files) {
    if (!entry.is_object() || entry.value("name", std::string()) != name) continue;
    const auto bytes = entry.value("bytes", static_cast<std::uint64_t>(0));
    const std::string hash = entry.value("hash", std::string());
    if (bytes != content.size() || hash != outputHash(content)) {
      throw ParseError(file.string(), 0,
                       "is not the file " + manifestPath.string() + " lists (" +
                           std::to_string(bytes) + " bytes, hash " + hash + "; found " +
                           std::to_string(content.size()) + " bytes, hash " + outputHash(content) +
                           "): the output set is mixed, left by an interrupted write or edited "
                           "since; re-run `stepgraph analyze`, or delete " +
                           manifestPath.string() + " to use the file as it is");
    }
    return;
  }
}

void refuseOverwritingInputs(const std::vector<NamedPath>& outputs,
                             const std::vector<fs::path>& inputs) {
  // Existing files are compared by device and inode (links and other spellings included); an
  // output that does not exist yet can only clash with another output of the same path.
  auto identity = [](const fs::path& p) -> std::optional<std::pair<dev_t, ino_t>> {
    struct stat st {};
    if (p.empty() || ::stat(p.c_str(), &st) != 0) return std::nullopt;
    return std::make_pair(st.st_dev, st.st_ino);
  };
  auto same = [&](const fs::path& a, const fs::path& b) {
    const auto x = identity(a), y = identity(b);
    if (x || y) return x && y && *x == *y;
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(a, ec), q = fs::weakly_canonical(b, ec);
    return !p.empty() && p == q;
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    const auto outId = identity(out.path);
    for (const fs::path& in : inputs) {
      if (outId && !in.empty() && identity(in) == outId) {
        throw OutputError(out.option + " " + out.path.string() + " is the input " + in.string() +
                          ": refusing to overwrite an input (choose another output path)");
      }
    }
    for (size_t k = 0; k < i; ++k) {
      if (!outputs[k].path.empty() && same(out.path, outputs[k].path)) {
        throw OutputError(out.option + " " + out.path.string() + " is the same file as " +
                          outputs[k].option + " " + outputs[k].path.string() +
                          ": expected two different output paths");
      }
    }
  }
}

std::string readFileText(const fs::path& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the fstat below then refuses it.
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  const int fd = file.get();
  if (fd < 0) {
    const int err = errno;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      throw ParseError(path.string(), 0, "is a folder, expected a file");
    }
    throw ParseError(path.string(), 0, std::string("cannot open: ") + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    throw ParseError(path.string(), 0, std::string("cannot examine: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw ParseError(path.string(), 0, "is a folder, expected a file");
  if (!S_ISREG(st.st_mode)) {
    throw ParseError(path.string(), 0,
                     "is " + kindOf(st.st_mode) +
                         ", expected a regular file (only regular files "
                         "are read: a FIFO can block forever and a device need never end)");
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  const std::uint64_t cap = limits().fileBytes;
  if (size > cap) {
    throw ParseError(path.string(), 0,
                     "is " + std::to_string(size) + " bytes, more than an input may be " +
                         limitHint("file_bytes"));
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  // One allocation and one read loop (the parsers are fast enough that a chunked copy would
  // show up in profiles). A file that grows while read is cut at the cap, and reported.
  std::string text(static_cast<size_t>(size), '\0');
  size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ParseError(path.string(), 0, std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) break;  // the file shrank
    got += static_cast<size_t>(n);
  }
  text.resize(got);
  char extra[4096];
  for (;;) {
    const ssize_t n = ::read(fd, extra, sizeof extra);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (text.size() + static_cast<size_t>(n) > cap) {
      throw ParseError(
          path.string(), 0,
          "grew beyond the size an input may be while it was read " + limitHint("file_bytes"));
    }
    text.append(extra, static_cast<size_t>(n));
  }
  return text;
}

}  // namespace stepgraph::io
