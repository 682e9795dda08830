#pragma once
// Atomic output: readers of `path` see either the old file or the complete new one, never a
// half-written file (a crash or a full disk leaves the old content in place).

#include <filesystem>
#include <string>
#include <string_view>

namespace stepgraph::io {

/// Writes `content` to a temporary file next to `path`, flushes it to disk and renames it over
/// `path`. Creates missing parent folders. Throws std::runtime_error naming the path and the
/// system error on failure (the temporary file is removed).
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file into memory. Throws ParseError(path, 0, ...) when it cannot be read.
std::string readFileText(const std::filesystem::path& path);

}  // namespace stepgraph::io
