// The atomic writer, the output-set writer and the guarded reader (AtomicFile.h).
#include "stepgraph/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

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

FilePolicy& policy() {
  static FilePolicy value;
  return value;
}

// Refuses to follow a symbolic link, anywhere in an output path, that neither the caller nor
// root owns: as fs.protected_symlinks does in world-writable sticky folders, here in every
// folder (root's `analyze --out SHARED` replaced a root-only file through a link another user
// planted as SHARED/report.md). A link the caller made, or root, is followed as before.
void refuseForeignLinks(const fs::path& path) {
  if (policy().writeThroughForeignLinks) return;
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return;
  const uid_t me = ::geteuid();
  fs::path prefix;
  for (const fs::path& part : absolute) {
    prefix /= part;
    struct stat st {};
    if (::lstat(prefix.c_str(), &st) != 0) return;  // the rest does not exist yet
    if (!S_ISLNK(st.st_mode) || st.st_uid == me || st.st_uid == 0) continue;
    std::error_code ignored;
    const fs::path points = fs::read_symlink(prefix, ignored);
    throw OutputError(path.string() + ": " + prefix.string() + " is a symbolic link (to " +
                      points.string() + ") owned by another user (uid " +
                      std::to_string(st.st_uid) +
                      "), not by you or root: refusing to write through it (a link another "
                      "user planted could make this command replace any file you may write; "
                      "--write-through-foreign-links allows it)");
  }
}

// The links an output set keeps in its folder (DIR/lookup.json -> .stepgraph/current/lookup.json):
// replaced, never written through, when a file of that name is written on its own.
bool isSetLink(const fs::path& path) {
  std::error_code ec;
  const fs::path points = fs::read_symlink(path, ec);
  return !ec && points == fs::path(kOutputSetFolder) / "current" / path.filename();
}

// Whether a process of this machine has that id (EPERM: it exists, another user's).
bool alive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

// The writer's process id in a temporary's name: ".NAME.tmp-PID-N.EXT", "current.tmp-PID-N",
// "SETID-PID-N" (set folders); 0 when the name is none of these.
long writerOf(const std::string& name, const std::string& marker) {
  const size_t at = name.rfind(marker);
  if (at == std::string::npos) return 0;
  const char* digits = name.c_str() + at + marker.size();
  char* end = nullptr;
  const long pid = std::strtol(digits, &end, 10);
  return end != digits && *end == '-' ? pid : 0;
}

}  // namespace

void refuseKernelFile(int fd, const fs::path& path) {
  // What /proc, /sys and their kin hold are the kernel's answers, not files: a take linked to
  // /proc/self/environ put the environment into stderr and report.md.
  struct statfs fs {};
  if (::fstatfs(fd, &fs) != 0) return;
  static constexpr struct {
    unsigned long magic;
    const char* name;
  } kKernel[] = {{0x9fa0, "/proc"},          {0x62656572, "/sys"},     {0x64626720, "debugfs"},
                 {0x73636673, "securityfs"}, {0x74726163, "tracefs"},  {0x27e0eb, "cgroup"},
                 {0x63677270, "cgroup2"},    {0x62656570, "configfs"}, {0xde5e81e4, "efivarfs"},
                 {0xcafe4a11, "bpf"}};
  for (const auto& k : kKernel) {
    if (static_cast<unsigned long>(fs.f_type) == k.magic) {
      throw ParseError(path.string(), 0,
                       std::string("is a file of ") + k.name +
                           " (what the kernel reports, not a file to read): refused as an input");
    }
  }
}

const FilePolicy& filePolicy() {
  return policy();
}

void setFilePolicy(const FilePolicy& value) {
  policy() = value;
}

void removeStaleTemporaries(const fs::path& folder) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() < 2 || name[0] != '.') continue;
    const long pid = writerOf(name, ".tmp-");
    if (pid > 0 && !alive(pid)) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);  // left by a writer that died (kill -9, a crash)
    }
  }
}

namespace {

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
  refuseForeignLinks(destination);
  struct stat link {};
  if (::lstat(destination.c_str(), &link) != 0) {
    if (errno == ENOENT) return t;  // a new file
    throw OutputError(systemError("examine", destination, errno));
  }
  if (S_ISLNK(link.st_mode) && isSetLink(destination)) {
    // A file of an output set written on its own: it replaces the set's link, not the set's
    // file (a set is never changed once written; the folder leaves the set, leaveOutputSet).
    t.exists = false;
    return t;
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
// Continued from `h` (the hash of what came before), so that a file is hashed as it is written.
// Eight bytes per load: the same hash as byte by byte, without a load per byte.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  constexpr std::uint64_t kPrime = 0x100000001b3ull;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    std::uint64_t word;
    std::memcpy(&word, p, sizeof word);
    for (int b = 0; b < 8; ++b) {  // little-endian: the first byte is the lowest
      h ^= (word >> (8 * b)) & 0xffu;
      h *= kPrime;
    }
  }
  for (; n > 0; --n, ++p) {
    h ^= *p;
    h *= kPrime;
  }
  return h;
}

std::string hexHash(std::uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

// Size and hash of a file a library wrote at an AtomicFile's temporary path, read in blocks
// (an output, so no input limit applies: it is the tool's own file).
std::pair<std::uint64_t, std::uint64_t> hashFile(const fs::path& path) {
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.get() < 0) throw OutputError(systemError("reopen", path, errno));
  std::string block(1u << 20, '\0');
  std::uint64_t bytes = 0, h = 0xcbf29ce484222325ull;
  for (;;) {
    const ssize_t n = ::read(file.get(), block.data(), block.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw OutputError(systemError("read back", path, errno));
    }
    if (n == 0) break;
    h = fnv1a64(std::string_view(block.data(), static_cast<size_t>(n)), h);
    bytes += static_cast<std::uint64_t>(n);
  }
  return {bytes, h};
}

// A file of an output set replaced on its own (the studio's "Save table" into an analyze
// folder) ends the set: its manifest would otherwise call the new file a mix-up.
void leaveOutputSet(const fs::path& file) {
  const fs::path manifestPath = file.parent_path() / kOutputSetManifest;
  std::error_code ec;
  if (file.filename() == kOutputSetManifest || !fs::is_regular_file(manifestPath, ec)) return;
  // (Through the set's link, DIR/outputs.json is the current set's; the link goes, the set stays.)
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
  refuseForeignLinks(destination);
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
  removeStaleTemporaries(folder.empty() ? fs::path(".") : folder);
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
  writtenHash_ = fnv1a64(bytes, writtenHash_);
  writtenBytes_ += bytes.size();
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

void AtomicFile::commit(FolderFlush folder) {
  if (committed_) return;
  finish();
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw OutputError(systemError("rename " + temporary_.string() + " to", target_, errno));
  }
  committed_ = true;
  if (folder == FolderFlush::now) syncFolder(target_.parent_path());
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
  return hexHash(fnv1a64(content));
}

namespace {

// A symbolic link created atomically at `path` (a temporary link renamed over it): whatever was
// there (a regular file of an older layout, a foreign link) is replaced, never written through.
void placeLink(const fs::path& target, const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path temporary =
      path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                            "-" + std::to_string(counter++));
  if (::symlink(target.c_str(), temporary.c_str()) != 0)
    throw OutputError(systemError("create the link", temporary, errno));
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    throw OutputError(systemError("place the link", path, err));
  }
}

// The set folder a set's `current` link names ("sets/ID"), or empty.
std::string currentSet(const fs::path& base) {
  std::error_code ec;
  const fs::path points = fs::read_symlink(base / "current", ec);
  return ec ? std::string() : points.filename().string();
}

// Removes what writers left in DIR/.stepgraph: sets that are neither the current nor `keep`
// (the previous one, which a reader may still be reading) and whose writer is gone, and stale
// temporary links.
void pruneSets(const fs::path& base, const std::string& current, const std::string& keep) {
  removeStaleTemporaries(base);
  std::error_code ec;
  for (fs::directory_iterator it(base / "sets", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == current || name == keep) continue;
    // "20261224T213000Z-PID-N": another live writer's set is left to it.
    const size_t dash = name.find('-');
    const long pid =
        dash == std::string::npos ? 0 : std::strtol(name.c_str() + dash + 1, nullptr, 10);
    if (pid > 0 && alive(pid) && pid != ::getpid()) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

// A set folder being written: removed again unless published.
struct StagedSet {
  fs::path path;
  bool published = false;
  ~StagedSet() {
    if (published || path.empty()) return;
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// The work of staging a set: each file written, hashed and flushed (fsync: mostly waiting for
// the disk and a journal commit, which several at once share) on a thread of its own, in the
// set's order, at most kMaxTasks at a time; the pruning of older sets beside them. Joined
// before the files they write are destroyed (declared after them).
class StagingTasks {
 public:
  StagingTasks() = default;
  StagingTasks(const StagingTasks&) = delete;
  StagingTasks& operator=(const StagingTasks&) = delete;
  ~StagingTasks() {
    for (std::future<void>& t : tasks_) {
      if (t.valid()) t.wait();  // an exception is on its way out: only joined
    }
  }

  // Starts `task`; what it works on is not touched by the caller until wait().
  void start(std::function<void()> task) {
    if (tasks_.size() >= kMaxTasks) tasks_[tasks_.size() - kMaxTasks].wait();
    try {
      tasks_.push_back(std::async(std::launch::async, task));
    } catch (const std::system_error&) {
      // No thread to be had (a process at its thread limit): done here instead.
      std::promise<void> done;
      try {
        task();
        done.set_value();
      } catch (...) {
        done.set_exception(std::current_exception());
      }
      tasks_.push_back(done.get_future());
    }
  }

  // Waits for every task; throws the failure of the first one (in the order started) that
  // failed.
  void wait() {
    for (std::future<void>& t : tasks_) t.wait();
    for (std::future<void>& t : tasks_) t.get();
    tasks_.clear();
  }

 private:
  static constexpr size_t kMaxTasks = 8;
  std::vector<std::future<void>> tasks_;
};

// A staged file and what the manifest lists of it.
struct StagedFile {
  std::unique_ptr<AtomicFile> file;
  std::uint64_t bytes = 0, hash = 0;
};

}  // namespace

void writeFileSet(const fs::path& dir, const std::vector<OutputFile>& files,
                  const InputList& inputs) {
  std::set<std::string> names;
  std::vector<NamedPath> outputs;
  for (const OutputFile& f : files) {
    const fs::path name(f.name);
    if (f.name.empty() || name.has_parent_path() || f.name == "." || f.name == ".." ||
        f.name == kOutputSetManifest || f.name == kOutputSetFolder ||
        !names.insert(f.name).second) {
      throw OutputError(dir.string() + ": invalid or repeated output name '" + f.name + "'");
    }
    outputs.push_back({"output", dir / f.name});
  }
  outputs.push_back({"output", dir / kOutputSetManifest});
  refuseOverwritingInputs(outputs, inputs);
  refuseForeignLinks(dir / kOutputSetFolder / "current");
  // A name of the set taken by a folder (or a device) is refused before anything is written.
  for (const NamedPath& out : outputs) {
    struct stat st {};
    if (::lstat(out.path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
      throw OutputError(out.path.string() + ": is " + kindOf(st.st_mode) +
                        ", not a file of an output set: refusing to replace it");
    }
  }
  const fs::path base = dir / kOutputSetFolder;
  std::error_code ec;
  fs::create_directories(base / "sets", ec);
  if (ec)
    throw OutputError("cannot create folder " + (base / "sets").string() + ": " + ec.message());
  const std::string previous = currentSet(base);
  removeStaleTemporaries(dir);

  // The new set, in a folder of its own (named by time and writer): written, flushed and
  // checked whole before anything a reader sees changes. A failure here (a full disk, a
  // refused file) removes it and leaves the previous set as it was.
  static std::atomic<unsigned> counter{0};
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
  const std::string id =
      std::string(stamp) + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  StagedSet staged{base / "sets" / id};
  if (::mkdir(staged.path.c_str(), 0777) != 0)
    throw OutputError(systemError("create folder", staged.path, errno));
  // Each file is written, hashed and flushed on a thread of its own (the write functions run
  // concurrently: a file's bytes may be formatted by its function while another is copied),
  // and older sets are pruned beside them. Nothing is renamed before every file is flushed,
  // and the staged folder is flushed once for all the renames (no reader sees it before the
  // switch below).
  std::vector<StagedFile> staging(files.size());
  for (size_t i = 0; i < files.size(); ++i)
    staging[i].file = std::make_unique<AtomicFile>(staged.path / files[i].name);
  StagingTasks tasks;  // after `staging`: joined before the files are destroyed
  StagingTasks pruning;
  pruning.start([&base, &previous, &id] { pruneSets(base, previous, id); });
  // The new folder's name in sets/ is made durable too (the switch will point at it).
  tasks.start([sets = base / "sets"] { syncFolder(sets); });
  for (size_t i = 0; i < files.size(); ++i) {
    tasks.start([&f = files[i], &staged = staging[i]] {
      AtomicFile& file = *staged.file;
      f.write(file);
      // Hashed as written; read back (in blocks, never through the input reader) only when a
      // library filled the temporary file itself.
      std::tie(staged.bytes, staged.hash) = file.writtenThroughWrite()
                                                ? std::pair(file.writtenBytes(), file.writtenHash())
                                                : hashFile(file.temporaryPath());
      file.finish();
    });
  }
  tasks.wait();
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (size_t i = 0; i < files.size(); ++i) {
    list.push_back(
        {{"name", files[i].name}, {"bytes", staging[i].bytes}, {"hash", hexHash(staging[i].hash)}});
  }
  const nlohmann::ordered_json manifest = {
      {"schema", kOutputSetSchema}, {"hash", "fnv1a64"}, {"files", std::move(list)}};
  AtomicFile manifestFile(staged.path / kOutputSetManifest);
  manifestFile.write(manifest.dump(1) + "\n");
  manifestFile.finish();
  for (const StagedFile& f : staging) f.file->commit(AtomicFile::FolderFlush::byCaller);
  manifestFile.commit(AtomicFile::FolderFlush::byCaller);
  syncFolder(staged.path);

  pruning.wait();
  // The switch: one link, renamed over the last (atomic): a reader sees the old set or the new
  // one, whatever happens from here (kill -9 included).
  placeLink(fs::path("sets") / id, base / "current");
  staged.published = true;
  syncFolder(base);
  // The names in DIR point through the current set (made once; a regular file left by an older
  // stepgraph, or a link someone planted, is replaced by the link, not written through).
  std::vector<std::string> linked(names.begin(), names.end());
  linked.push_back(kOutputSetManifest);
  bool placed = false;
  for (const std::string& name : linked) {
    if (!isSetLink(dir / name)) {
      placeLink(fs::path(kOutputSetFolder) / "current" / name, dir / name);
      placed = true;
    }
  }
  // DIR changed only where a link was placed (a set written over the last one with the same
  // names changes nothing there: the switch was the link in DIR/.stepgraph).
  if (placed) syncFolder(dir);
  // The previous set stays until the next write (a reader that opened it may still be reading);
  // older ones go.
  pruneSets(base, id, previous);
}

fs::path outputSetFolderOf(const fs::path& file) {
  // Only a set's own link is resolved: any other file (or link) is read where it is named, and
  // named so in messages.
  if (!isSetLink(file)) return file.parent_path();
  std::error_code ec;
  const fs::path resolved = fs::canonical(file, ec);
  return ec ? file.parent_path() : resolved.parent_path();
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
                           "): edited since its set was written; re-run `stepgraph analyze` "
                           "for a new set, or, to use the edited file on purpose, save it under "
                           "another name outside the set (it then is no member, and the set's "
                           "report does not claim to describe it)");
    }
    return;
  }
}

std::string FileIdentity::text() const {
  return std::to_string(device) + ":" + std::to_string(inode);
}

std::optional<FileIdentity> FileIdentity::parse(std::string_view text) {
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string device(text.substr(0, colon)), inode(text.substr(colon + 1));
  char* end = nullptr;
  FileIdentity id;
  id.device = std::strtoull(device.c_str(), &end, 10);
  if (device.empty() || *end != '\0') return std::nullopt;
  id.inode = std::strtoull(inode.c_str(), &end, 10);
  if (inode.empty() || *end != '\0') return std::nullopt;
  return id;
}

std::optional<FileIdentity> FileIdentity::of(const fs::path& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileIdentity{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

void refuseOverwritingInputs(const std::vector<NamedPath>& outputs,
                             const std::vector<fs::path>& inputs) {
  InputList list;
  list.paths = inputs;
  refuseOverwritingInputs(outputs, list);
}

void refuseOverwritingInputs(const std::vector<NamedPath>& outputs, const InputList& inputs) {
  // Existing files are compared by device and inode (links and other spellings included); an
  // output that does not exist yet can only clash with another output of the same path.
  auto same = [&](const fs::path& a, const fs::path& b) {
    const auto x = FileIdentity::of(a), y = FileIdentity::of(b);
    if (x || y) return x && y && *x == *y;
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(a, ec), q = fs::weakly_canonical(b, ec);
    return !p.empty() && p == q;
  };
  auto refuse = [](const NamedPath& out, const std::string& what) {
    throw OutputError(out.option + " " + out.path.string() + " is " + what +
                      ": refusing to overwrite an input (choose another output path)");
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    if (const auto outId = FileIdentity::of(out.path)) {
      for (const fs::path& in : inputs.paths) {
        if (!in.empty() && FileIdentity::of(in) == outId) refuse(out, "the input " + in.string());
      }
      for (const FileIdentity& recorded : inputs.identities) {
        if (recorded == *outId)
          refuse(out, "a take the table was analysed from (file " + recorded.text() + ")");
      }
      // Found wherever it lies now: the output's path, links resolved, ends with a motion file's
      // path as the dataset names it ("/elsewhere/cmu_bvh/02/02_02.bvh").
      std::error_code ec;
      const std::string resolved = "/" + fs::canonical(out.path, ec).generic_string();
      for (const std::string& motion : inputs.motionPaths) {
        const std::string tail = "/" + fs::path(motion).lexically_normal().generic_string();
        if (!ec && tail.size() > 1 && resolved.size() >= tail.size() &&
            resolved.compare(resolved.size() - tail.size(), tail.size(), tail) == 0)
          refuse(out, "the motion file " + motion + " of the dataset");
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

InputFile::InputFile(const fs::path& path) : path_(path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the fstat below then refuses it.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      throw ParseError(path.string(), 0, "is a folder, expected a file");
    }
    throw ParseError(path.string(), 0, std::string("cannot open: ") + std::strerror(err));
  }
  try {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
      throw ParseError(path.string(), 0, std::string("cannot examine: ") + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) throw ParseError(path.string(), 0, "is a folder, expected a file");
    refuseKernelFile(fd_, path);
    if (!S_ISREG(st.st_mode)) {
      throw ParseError(path.string(), 0,
                       "is " + kindOf(st.st_mode) +
                           ", expected a regular file (only regular files "
                           "are read: a FIFO can block forever and a device need never end)");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
    cap_ = limits().fileBytes;
    if (size_ > cap_) {
      throw ParseError(path.string(), 0,
                       "is " + std::to_string(size_) + " bytes, more than an input may be " +
                           limitHint("file_bytes"));
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

size_t InputFile::appendTo(std::string& out, size_t maxBytes) {
  // Read into a piece that stays in cache, then appended: the string grows by what was read,
  // never zero-filled first.
  if (!piece_) {
    // The size fstat gave, and one byte more to see the end (or growth) in the same read.
    constexpr std::uint64_t kSmallestPiece = 4096;
    pieceBytes_ = static_cast<size_t>(
        std::min<std::uint64_t>(kPieceBytes, std::max(kSmallestPiece, size_ + 1)));
    piece_.reset(new char[pieceBytes_]);  // not value-initialised: no zero fill
  }
  const size_t want = std::min(maxBytes, pieceBytes_);
  for (;;) {
    const ssize_t n = ::read(fd_, piece_.get(), want);
    if (n < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      throw ParseError(path_.string(), 0,
                       "read error at byte " + std::to_string(offset_) + ": " + std::strerror(err));
    }
    if (n == 0) return 0;  // the end (a file that shrank ends where it ends)
    if (offset_ + static_cast<std::uint64_t>(n) > cap_) {
      throw ParseError(
          path_.string(), 0,
          "grew beyond the size an input may be while it was read " + limitHint("file_bytes"));
    }
    out.append(piece_.get(), static_cast<size_t>(n));
    offset_ += static_cast<std::uint64_t>(n);
    return static_cast<size_t>(n);
  }
}

std::string readFileText(const fs::path& path) {
  InputFile file(path);
  // Reserved once (the size fstat gave) and filled by appending what each read returns: no
  // zero fill of the whole text first (one more pass over a long capture's gigabytes) and no
  // reallocation. A file that grows while read is read on, up to the cap, and reported.
  std::string text;
  text.reserve(static_cast<size_t>(file.size()));
  while (file.appendTo(text, InputFile::kPieceBytes) > 0) {
  }
  return text;
}

}  // namespace stepgraph::io
