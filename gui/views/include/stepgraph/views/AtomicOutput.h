#pragma once
// Atomic outputs for writers that insist on writing a file themselves (VTK's exporters): they
// write to a temporary name in the destination folder, and commit() renames it over the
// destination, so a reader never sees half a file and a failed export leaves the old one.
// A thin face of io::AtomicFile, the one atomic writer (fsync, symlinks written through, mode
// kept, non-regular destinations refused: stepgraph/io/AtomicFile.h).

#include <filesystem>
#include <string_view>

#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::views {

class AtomicOutput {
 public:
  /// Creates the destination folder if needed. The temporary name keeps the destination's
  /// extension (GL2PS wants a prefix: use temporary() without its extension). Throws
  /// io::OutputError (a std::runtime_error) for a destination that may not be replaced.
  explicit AtomicOutput(std::filesystem::path destination);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// The temporary path to write to (same folder, hidden name, same extension).
  const std::filesystem::path& temporary() const { return file_.temporaryPath(); }
  /// Throws std::runtime_error (naming the destination) when the temporary file is missing or
  /// empty, or the rename fails.
  void commit();

 private:
  std::filesystem::path destination_;
  io::AtomicFile file_;  ///< removes the temporary file unless committed
};

/// Writes `bytes` to `path` atomically (io::writeFileAtomic).
void writeBytesAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace stepgraph::views
