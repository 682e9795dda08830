#pragma once
// The one way stepgraph writes and reads files (every output of the CLI, the studio and the
// views' exporters goes through AtomicFile; every input through readFileText).
//
// Outputs are atomic: readers of a path see either the old file or the complete new one, never
// a half-written file; a crash or a full disk leaves the old content in place. Policy
// (docs/reliability.md, "Outputs"):
//   * the destination is a regular file or does not exist yet; anything else (a device such as
//     /dev/null, a FIFO, a socket, a folder) is refused, never replaced;
//   * a symbolic link is written through: the file it resolves to is replaced and the link
//     stays; a dangling link (or a loop) is refused, and so is a link, anywhere in the path,
//     that neither the caller nor root owns (FilePolicy); an output set's own links
//     (writeFileSet) are replaced instead;
//   * a replaced file keeps its permission bits (and its owner and group where the process may
//     set them); a new file gets 0666 minus the umask;
//   * the content goes to a hidden temporary file in the target's folder (so the rename stays
//     on one file system), which is fsynced, renamed over the target, and the folder fsynced.
// A replaced file that had other hard links stops sharing them (rename gives it a new inode).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph::io {

/// An output that is refused or could not be written; what() names the path and why.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One atomic output file. Write the content with write(), or let a library write the file at
/// temporaryPath() (VTK's exporters), then commit(). Destroyed without commit() (an exception
/// on the way), it removes the temporary file and leaves the destination as it was.
class AtomicFile {
 public:
  /// Checks the destination against the policy above, creates missing parent folders and the
  /// temporary file. Throws OutputError.
  explicit AtomicFile(const std::filesystem::path& destination);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The path as given.
  const std::filesystem::path& destination() const { return destination_; }
  /// The file that will be replaced: the destination with symbolic links resolved.
  const std::filesystem::path& target() const { return target_; }
  /// Hidden, in the target's folder, with the target's extension (".name.tmp-PID-N.ext").
  const std::filesystem::path& temporaryPath() const {
    pathHandedOut_ = true;
    return temporary_;
  }

  /// Appends to the temporary file, hashing the bytes on the way (writtenHash). Throws
  /// OutputError (e.g. "No space left on device").
  void write(std::string_view bytes);
  /// The bytes write() appended so far and their FNV-1a hash (what outputs.json lists): an
  /// output set hashes its files as they are written, never by reading them back (a file the
  /// tool writes is no input, and no input limit applies to it).
  std::uint64_t writtenBytes() const { return writtenBytes_; }
  std::uint64_t writtenHash() const { return writtenHash_; }
  /// Whether every byte of the file came through write() (false once temporaryPath() was
  /// handed out: a library may have written the file itself).
  bool writtenThroughWrite() const { return !pathHandedOut_; }
  /// Flushes the temporary file to disk with the target's mode, without renaming it yet
  /// (writeFileSet stages every file of a set before renaming any, each written and flushed
  /// on a thread of its own). Throws OutputError.
  void finish();
  /// Who makes the rename durable: commit() itself (fsync of the folder), or the caller, which
  /// renames several files into one folder and fsyncs it once after the last (writeFileSet's
  /// staged set, which no reader sees until the caller publishes it).
  enum class FolderFlush { now, byCaller };
  /// Renames the finished temporary file over the target and, by default, fsyncs the folder
  /// (finish() first if not done). Throws OutputError.
  void commit(FolderFlush folder = FolderFlush::now);

 private:
  std::filesystem::path destination_, target_, temporary_;
  int fd_ = -1;
  bool keepMode_ = false;
  unsigned mode_ = 0;
  unsigned owner_ = 0, group_ = 0;
  bool finished_ = false, committed_ = false;
  std::uint64_t writtenBytes_ = 0;
  std::uint64_t writtenHash_ = 0xcbf29ce484222325ull;  // FNV-1a offset basis
  mutable bool pathHandedOut_ = false;
};

/// Writes `content` to `path` atomically (AtomicFile). Throws OutputError naming the path and
/// the system error.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

/// One file of an output set: its name inside the set's folder and how to write it.
struct OutputFile {
  std::string name;
  /// write() the bytes, or fill temporaryPath(); called on a thread of its own, beside the
  /// other files' (writeFileSet)
  std::function<void(AtomicFile&)> write;
  static OutputFile bytes(std::string name, std::string content);
};

/// A file by device and inode: what names it whatever its path ("2049:131075").
struct FileIdentity {
  std::uint64_t device = 0, inode = 0;
  bool operator==(const FileIdentity& o) const { return device == o.device && inode == o.inode; }
  std::string text() const;
  static std::optional<FileIdentity> parse(std::string_view text);
  /// Of an existing file (links followed); nullopt when it does not exist.
  static std::optional<FileIdentity> of(const std::filesystem::path& path);
};

/// What a command's outputs may not replace (io::ProtectedInputs builds it, the one way for
/// every command and the studio).
struct InputList {
  std::vector<std::filesystem::path> paths;  ///< read by this run: compared by identity
  /// Identities recorded when inputs were read before (a table's takes, TakeSource::fileIds):
  /// they still name a take whose path no longer resolves (a table moved away from its data).
  std::vector<FileIdentity> identities;
  /// Motion files by the path a table or manifest names them with ("cmu_bvh/02/02_02.bvh"):
  /// an existing output whose path ends with one is a motion file of the dataset, wherever it
  /// lies now.
  std::vector<std::string> motionPaths;
};

/// The set manifest, in the set's folder, listing each file's size and hash.
inline constexpr const char* kOutputSetManifest = "outputs.json";
inline constexpr const char* kOutputSetSchema = "stepgraph.outputs/1";
/// Where a folder's output sets live: DIR/.stepgraph/sets/ID/ (each set whole), and
/// DIR/.stepgraph/current, the link naming the current one.
inline constexpr const char* kOutputSetFolder = ".stepgraph";

/// Writes `files` into `dir` as one set that readers see switch at once, whatever happens (a
/// full disk, kill -9): every file is written and flushed into a new folder of its own
/// (DIR/.stepgraph/sets/ID, with its manifest outputs.json), then the one link
/// DIR/.stepgraph/current is renamed to name it, and DIR/NAME are links through it
/// (DIR/lookup.json -> .stepgraph/current/lookup.json: made once, and replaced, never written
/// through, where a regular file of an older layout or a link someone planted stands). A
/// failure before the switch removes the new folder and leaves the previous set as it was. The
/// previous set is kept until the next write (a reader may still be reading it); older ones,
/// and what writers that died left (sets, `.NAME.tmp-PID-N` files of processes that no longer
/// run), are removed. Each file is written by its write function, hashed and flushed (fsync)
/// on a thread of its own, the files concurrently (their write functions must not share state
/// without a lock), and the set waits for all of them (a failed one fails the set, naming the
/// first file in the set's order that failed) before anything is renamed. Before anything is
/// written, no file of the set may be one of `inputs` (refuseOverwritingInputs), and no link in
/// `dir` another user owns is followed (FilePolicy). Throws OutputError naming the file that
/// failed.
void writeFileSet(const std::filesystem::path& dir, const std::vector<OutputFile>& files,
                  const InputList& inputs = {});

/// The folder of the output set a file belongs to, with links resolved (DIR/lookup.json ->
/// DIR/.stepgraph/sets/ID): a reader that reads several files of one set resolves this once
/// and reads them all from it, so a set switched meanwhile cannot mix them. For any other file
/// (a link included), the folder it is named in.
std::filesystem::path outputSetFolderOf(const std::filesystem::path& file);

/// Removes the temporary files (".NAME.tmp-PID-N.EXT") in `folder` whose writer no longer runs
/// (a process killed while writing leaves them). Temporaries of live processes are left alone.
void removeStaleTemporaries(const std::filesystem::path& folder);

/// What reading and writing may do beyond the defaults, for the whole run (the CLI sets it from
/// its flags, like the limits; the studio keeps the defaults).
struct FilePolicy {
  /// By default a symbolic link owned by neither the caller nor root is refused anywhere in an
  /// output path (as the kernel's fs.protected_symlinks does in world-writable sticky folders):
  /// a link another user planted could make a privileged run replace any file.
  /// `--write-through-foreign-links` sets this.
  bool writeThroughForeignLinks = false;
  /// By default a manifest row naming a file outside the manifest's folder ("../x.bvh", an
  /// absolute path) is a failure of that row: a manifest from elsewhere could otherwise read
  /// any file. `--allow-outside-manifest` sets this.
  bool readOutsideManifestFolder = false;
};
const FilePolicy& filePolicy();
/// Process-wide, like the limits: set once at start-up, before anything is read or written.
void setFilePolicy(const FilePolicy& policy);
/// Sets a policy for a scope and restores the previous one (tests).
class ScopedFilePolicy {
 public:
  explicit ScopedFilePolicy(const FilePolicy& policy) : saved_(filePolicy()) {
    setFilePolicy(policy);
  }
  ~ScopedFilePolicy() { setFilePolicy(saved_); }
  ScopedFilePolicy(const ScopedFilePolicy&) = delete;
  ScopedFilePolicy& operator=(const ScopedFilePolicy&) = delete;

 private:
  FilePolicy saved_;
};

/// When `file`'s folder holds an output-set manifest that lists it, checks that `content` (the
/// file's bytes as read) is the one the set was written with (pass the file's path in its set,
/// outputSetFolderOf). A folder without a manifest (a hand-made table, a file written on its
/// own) passes. Throws ParseError naming the file, the manifest and what to do (re-run the
/// command that wrote the set).
void checkOutputSetMember(const std::filesystem::path& file, std::string_view content);
/// The hash the manifest records: 64-bit FNV-1a over the bytes, as 16 hex digits.
std::string outputHash(std::string_view content);

/// An output path with the option that named it ("--out"), for refusals.
struct NamedPath {
  std::string option;
  std::filesystem::path path;
};
/// Refuses before anything is written: an output that is (resolves to the same file as) one of
/// the inputs or their recorded identities, an existing output that is one of their motion
/// files, or two outputs that are the same file. Throws OutputError naming the option, the path
/// and the input it would destroy.
void refuseOverwritingInputs(const std::vector<NamedPath>& outputs, const InputList& inputs);
void refuseOverwritingInputs(const std::vector<NamedPath>& outputs,
                             const std::vector<std::filesystem::path>& inputs);

/// An input file read in pieces, with readFileText's checks: opened without waiting (a FIFO),
/// refused unless a regular file outside /proc, /sys and the like, its size within
/// limits().fileBytes before anything is read. Throws ParseError(path, 0, ...) naming what is
/// wrong, a read error with the byte it failed at.
class InputFile {
 public:
  static constexpr std::size_t kPieceBytes = std::size_t{1} << 20;
  explicit InputFile(const std::filesystem::path& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  /// The size the file had when opened.
  std::uint64_t size() const { return size_; }
  /// Bytes read so far.
  std::uint64_t offset() const { return offset_; }
  const std::filesystem::path& path() const { return path_; }
  /// Appends the next bytes, at most `maxBytes` (and kPieceBytes), to `out`: how many, 0 at
  /// the end. A file that grows beyond the limit while read is refused.
  std::size_t appendTo(std::string& out, std::size_t maxBytes);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0, offset_ = 0, cap_ = 0;
  /// Allocated at the first read, never zero-filled (read() writes what it returns), and no
  /// larger than the file needs: zeroing a 1 MiB piece per file read was 4 MiB of memset in a
  /// `synth` that reads 0.7 MB.
  std::unique_ptr<char[]> piece_;
  std::size_t pieceBytes_ = 0;
};

/// Reads a whole file into memory (an InputFile read to its end). Only regular files are read (a
/// FIFO would block, a device such as /dev/zero never ends), none of /proc, /sys and the like
/// (refuseKernelFile), and their size must be within limits().fileBytes, checked before reading.
/// Throws ParseError(path, 0,
/// ...) naming what is wrong.
std::string readFileText(const std::filesystem::path& path);
/// Throws ParseError(path, 0, ...) when the open descriptor `fd` is a file of /proc, /sys or
/// another of the kernel's file systems (through a link too: the file system is asked).
void refuseKernelFile(int fd, const std::filesystem::path& path);

}  // namespace stepgraph::io
