// UTF-8 checks and message-safe text (SafeText.h).
#include "stepgraph/io/SafeText.h"

#include <cstdio>

namespace stepgraph::io {

namespace {

// Length of the well-formed UTF-8 sequence at s[i], or 0 when the byte there does not start
// one (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t sequenceLength(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // beyond U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

}  // namespace

bool isValidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string validUtf8(std::string_view text) {
  if (isValidUtf8(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

std::string printable(std::string_view text, std::size_t maxWordBytes, std::size_t maxBytes) {
  std::string out;
  std::size_t word = 0;  // bytes of the current run of non-blanks (as read)
  std::size_t i = 0;
  for (; i < text.size() && out.size() < maxBytes;) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const bool blank = c == ' ' || c == '\t' || c == '\n';
    if (blank) {
      word = 0;
    } else if (++word > maxWordBytes) {
      // Skip to the end of this run, noting the cut once.
      out += "...";
      while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\n') ++i;
      word = 0;
      continue;
    }
    const std::size_t n = sequenceLength(text, i);
    if (n == 0 || (c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(c));
      out += hex;
      ++i;
    } else {
      out.append(text, i, n);
      word += n - 1;
      i += n;
    }
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size() - i) + " more bytes)";
  return out;
}

std::string quoteToken(std::string_view token, std::size_t maxBytes) {
  const bool cut = token.size() > maxBytes;
  // A UTF-8 sequence split by the cut shows as \xNN escapes, like any other invalid byte.
  const std::string_view kept = token.substr(0, cut ? maxBytes : token.size());
  return "'" + printable(kept, maxBytes, 4 * maxBytes + 16) + (cut ? "...'" : "'");
}

}  // namespace stepgraph::io
