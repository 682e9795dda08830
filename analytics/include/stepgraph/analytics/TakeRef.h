#pragma once
// A take's identity from the manifest row to the synthesised clip: the manifest id (the `file`
// value, or file@rep... for repeats) and whether it is the mirrored copy the analysis adds.
// Outputs (steps.csv, lookup.json, reports) name a copy "<id>#mirror"; name() writes that
// spelling and fromName() is the one place that reads it back.

#include <iosfwd>
#include <string>
#include <string_view>
#include <tuple>

namespace stepgraph {

struct TakeRef {
  std::string id;  ///< TakeSource::id: the manifest file value (never with the mirror suffix)
  bool mirrored = false;

  /// "<id>" or "<id>#mirror".
  std::string name() const;
  /// The inverse of name(): "<id>#mirror" is the mirrored copy of <id>, anything else an
  /// original (an id may itself contain '#').
  static TakeRef fromName(std::string_view name);
  /// The suffix that marks a mirrored copy in names ("#mirror"), for help texts.
  static std::string_view mirrorSuffix();

  /// The other copy of the same capture.
  TakeRef counterpart() const { return {id, !mirrored}; }

  friend bool operator==(const TakeRef& a, const TakeRef& b) {
    return a.mirrored == b.mirrored && a.id == b.id;
  }
  friend bool operator!=(const TakeRef& a, const TakeRef& b) { return !(a == b); }
  /// Ordered by id, the original before its mirrored copy.
  friend bool operator<(const TakeRef& a, const TakeRef& b) {
    return std::tie(a.id, a.mirrored) < std::tie(b.id, b.mirrored);
  }
};

/// Writes name() (for logs and test messages).
std::ostream& operator<<(std::ostream& out, const TakeRef& take);

}  // namespace stepgraph
