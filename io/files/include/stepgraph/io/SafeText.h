#pragma once
// Text from hostile files on its way into messages and JSON: invalid UTF-8 and control bytes
// made visible, endless tokens cut, so that an error message stays readable (and small) whatever
// the file held, and every JSON writer stays within UTF-8.

#include <cstddef>
#include <string>
#include <string_view>

namespace stepgraph::io {

/// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points beyond
/// U+10FFFF).
bool isValidUtf8(std::string_view text);

/// `text` with every byte that is not part of well-formed UTF-8 replaced by U+FFFD (what JSON
/// writers emit for names read from Latin-1 or binary files).
std::string validUtf8(std::string_view text);

/// For messages: invalid UTF-8 and control bytes (other than tab) written as \xnn, every run of
/// more than `maxWordBytes` non-blank bytes cut to that length plus "...", and the whole cut at
/// `maxBytes` plus "... (N more bytes)". A 2 MB token of binary garbage becomes a few hundred
/// readable bytes.
std::string printable(std::string_view text, std::size_t maxWordBytes = 200,
                      std::size_t maxBytes = 4096);

/// A token quoted for a message: 'abc', cut to `maxBytes` with "...", escaped as printable().
std::string quoteToken(std::string_view token, std::size_t maxBytes = 40);

}  // namespace stepgraph::io
