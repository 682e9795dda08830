#pragma once
// SHA-256 of bytes, as lower-case hex (64 characters): what `sha256sum` prints. The provenance
// records an annotations file by it, so that a reviewer can tell which file an analysis used.

#include <string>
#include <string_view>

namespace stepgraph::io {

std::string sha256Hex(std::string_view bytes);

}  // namespace stepgraph::io
