#pragma once
// Small text helpers shared by every layer (names compared case-insensitively, numbers written
// the same way everywhere): one definition instead of a copy per file.

#include <cstddef>
#include <string>
#include <string_view>

namespace stepgraph {

/// ASCII lower case (joint names, file extensions, manifest keywords).
std::string toLower(std::string_view text);
/// Without leading and trailing white space.
std::string_view trimmed(std::string_view text);
bool startsWith(std::string_view text, std::string_view prefix);
bool endsWith(std::string_view text, std::string_view suffix);

/// Cut to at most `maxBytes` bytes (on a UTF-8 boundary) with "..." appended when cut: a name
/// or key from a file, for a message (docs/reliability.md: tokens are cut at 200 bytes).
std::string shortened(std::string_view text, std::size_t maxBytes = 200);

/// The shortest text that reads back as exactly `value` ("0.1", "3", "1e-07").
std::string shortestText(double value);
/// Fixed-point with `decimals` digits, as printf's "%.*f" ("1.25"; "nan", "inf" as printf).
std::string fixedText(double value, int decimals);
/// At most `precision` significant digits, as an ostream would write it ("0.0166667", "1e+06").
std::string generalText(double value, int precision = 6);

}  // namespace stepgraph
