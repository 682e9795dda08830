#pragma once
// Atomic outputs for writers that insist on writing a file themselves (VTK's exporters): they
// write to a temporary name in the destination folder, and commit() renames it over the
// destination, so a reader never sees half a file and a failed export leaves the old one.

#include <filesystem>
#include <string_view>

namespace stepgraph::views {

class AtomicOutput {
 public:
  /// Creates the destination folder if needed. The temporary name keeps the destination's
  /// extension (GL2PS wants a prefix: use temporary() without its extension).
  explicit AtomicOutput(std::filesystem::path destination);
  ~AtomicOutput();  ///< removes the temporary file unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// The temporary path to write to (same folder, hidden name, same extension).
  const std::filesystem::path& temporary() const { return temporary_; }
  /// Throws std::runtime_error (naming the destination) when the temporary file is missing or
  /// empty, or the rename fails.
  void commit();

 private:
  std::filesystem::path destination_, temporary_;
  bool committed_ = false;
};

/// Writes `bytes` to `path` atomically (temporary file in the same folder, then rename).
void writeBytesAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace stepgraph::views
