#pragma once
// Internal helpers shared by the text readers: a line-aware tokenizer for headers and a fast
// number scanner for the frame data. Line numbers are 1-based; "\n", "\r\n" and a bare "\r"
// each end one line.

#include <fast_float/fast_float.h>

#include <cmath>
#include <string>
#include <string_view>

namespace stepgraph::io::detail {

inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\f' || c == '\v';
}
inline bool isEol(char c) {
  return c == '\n' || c == '\r';
}
inline bool isSpace(char c) {
  return isBlank(c) || isEol(c);
}

/// Skips one line ending at p (which must point at '\r' or '\n').
inline const char* skipEol(const char* p, const char* end) {
  if (*p == '\r' && p + 1 < end && p[1] == '\n') return p + 2;
  return p + 1;
}

/// Parses a double at p (an optional leading '+' is accepted, fast_float does not take it).
/// Returns the end of the number or nullptr when p does not start a number. Does not check
/// what follows the number nor whether it is finite.
inline const char* scanDouble(const char* p, const char* end, double& out) {
  const char* q = p;
  if (q < end && *q == '+') {
    ++q;
    if (q < end && (*q == '-' || *q == '+')) return nullptr;
  }
  const auto result = fast_float::from_chars(q, end, out);
  if (result.ec != std::errc() || result.ptr == q) return nullptr;
  return result.ptr;
}

/// The token starting at p (up to whitespace), shortened for messages.
inline std::string tokenAt(const char* p, const char* end) {
  if (p >= end) return "end of file";
  if (isEol(*p)) return "end of line";
  const char* q = p;
  while (q < end && !isSpace(*q)) ++q;
  std::string token(p, q);
  if (token.size() > 40) token = token.substr(0, 37) + "...";
  return "'" + token + "'";
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

inline bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

/// Whitespace-separated tokens with their line numbers; can also hand out the rest of the
/// current line (joint names may contain spaces).
class Tokenizer {
 public:
  Tokenizer(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {
    // A UTF-8 byte-order mark is not part of the first keyword.
    if (text.size() >= 3 && static_cast<unsigned char>(p_[0]) == 0xEF &&
        static_cast<unsigned char>(p_[1]) == 0xBB && static_cast<unsigned char>(p_[2]) == 0xBF) {
      p_ += 3;
    }
  }

  /// Skips whitespace (counting lines). Returns false at the end of the text, and then
  /// line() is the last line with content (where "unexpected end of file" should point).
  bool skipSpace() {
    while (p_ < end_) {
      if (isBlank(*p_)) {
        ++p_;
      } else if (isEol(*p_)) {
        p_ = skipEol(p_, end_);
        ++line_;
      } else {
        lastContentLine_ = line_;
        return true;
      }
    }
    line_ = lastContentLine_;
    return false;
  }

  /// Next token (empty at the end of the text); `line()` is then the token's line, or at the
  /// end of the text the last line with content (where "unexpected end of file" points).
  std::string_view next() {
    if (!skipSpace()) return {};
    const char* start = p_;
    while (p_ < end_ && !isSpace(*p_)) ++p_;
    return {start, static_cast<size_t>(p_ - start)};
  }

  /// Peeks at the next token without consuming it (line numbers stay unchanged).
  std::string_view peek() {
    const char* savedP = p_;
    const int savedLine = line_;
    const int savedContent = lastContentLine_;
    const std::string_view token = next();
    p_ = savedP;
    line_ = savedLine;
    lastContentLine_ = savedContent;
    return token;
  }

  /// The rest of the current line, trimmed, consuming it but not its line ending.
  std::string_view restOfLine() {
    const char* start = p_;
    while (p_ < end_ && !isEol(*p_)) ++p_;
    return trim({start, static_cast<size_t>(p_ - start)});
  }

  /// True when only blanks remain before the end of the current line.
  bool atEndOfLine() {
    while (p_ < end_ && isBlank(*p_)) ++p_;
    return p_ >= end_ || isEol(*p_);
  }

  int line() const { return line_; }
  const char* position() const { return p_; }
  const char* end() const { return end_; }
  /// Moves to `p` (which must be on the current line or the start of the next lines counted
  /// by the caller).
  void reset(const char* p, int line) {
    p_ = p;
    line_ = line;
  }

 private:
  const char* p_;
  const char* end_;
  int line_ = 1;
  int lastContentLine_ = 1;
};

}  // namespace stepgraph::io::detail
