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
//     stays; a dangling link (or a loop) is refused;
//   * a replaced file keeps its permission bits (and its owner and group where the process may
//     set them); a new file gets 0666 minus the umask;
//   * the content goes to a hidden temporary file in the target's folder (so the rename stays
//     on one file system), which is fsynced, renamed over the target, and the folder fsynced.
// A replaced file that had other hard links stops sharing them (rename gives it a new inode).

#include <filesystem>
#include <functional>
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
  const std::filesystem::path& temporaryPath() const { return temporary_; }

  /// Appends to the temporary file. Throws OutputError (e.g. "No space left on device").
  void write(std::string_view bytes);
  /// Flushes the temporary file to disk with the target's mode, without renaming it yet
  /// (writeFileSet stages every file of a set before renaming any). Throws OutputError.
  void finish();
  /// Renames the finished temporary file over the target and fsyncs the folder (finish()
  /// first if not done). Throws OutputError.
  void commit();

 private:
  std::filesystem::path destination_, target_, temporary_;
  int fd_ = -1;
  bool keepMode_ = false;
  unsigned mode_ = 0;
  unsigned owner_ = 0, group_ = 0;
  bool finished_ = false, committed_ = false;
};

/// Writes `content` to `path` atomically (AtomicFile). Throws OutputError naming the path and
/// the system error.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

/// One file of an output set: its name inside the set's folder and how to write it.
struct OutputFile {
  std::string name;
  std::function<void(AtomicFile&)> write;  ///< write() the bytes, or fill temporaryPath()
  static OutputFile bytes(std::string name, std::string content);
};

/// The set manifest: written last by writeFileSet, listing each file's size and hash.
inline constexpr const char* kOutputSetManifest = "outputs.json";
inline constexpr const char* kOutputSetSchema = "stepgraph.outputs/1";

/// Writes `files` into `dir` as one unit: every file is staged (written to its temporary file
/// and fsynced) before any is renamed into place, so a failure while writing (a full disk)
/// leaves the previous set complete and unchanged; then the files are renamed, and the set
/// manifest DIR/outputs.json last. Readers call checkOutputSetMember, which detects a set left
/// mixed by a crash between two renames. Before anything is written, no file of the set may be
/// one of `inputs` (refuseOverwritingInputs). Throws OutputError naming the file that failed.
void writeFileSet(const std::filesystem::path& dir, const std::vector<OutputFile>& files,
                  const std::vector<std::filesystem::path>& inputs = {});

/// When `file`'s folder holds an output-set manifest that lists it, checks that `content` (the
/// file's bytes as read) is the one the set was written with. A folder without a manifest (a
/// hand-made table, a file written on its own) passes. Throws ParseError naming the file, the
/// manifest and what to do (re-run the command that wrote the set).
void checkOutputSetMember(const std::filesystem::path& file, std::string_view content);
/// The hash the manifest records: 64-bit FNV-1a over the bytes, as 16 hex digits.
std::string outputHash(std::string_view content);

/// An output path with the option that named it ("--out"), for refusals.
struct NamedPath {
  std::string option;
  std::filesystem::path path;
};
/// Refuses before anything is written: an output that is (resolves to the same file as) one of
/// the `inputs`, or two outputs that are the same file. Throws OutputError naming the option,
/// the path and the input it would destroy.
void refuseOverwritingInputs(const std::vector<NamedPath>& outputs,
                             const std::vector<std::filesystem::path>& inputs);

/// Reads a whole file into memory. Only regular files are read (a FIFO would block, a device
/// such as /dev/zero never ends), and their size must be within limits().fileBytes, checked
/// before reading. Throws ParseError(path, 0, ...) naming what is wrong.
std::string readFileText(const std::filesystem::path& path);

}  // namespace stepgraph::io
