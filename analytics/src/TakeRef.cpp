#include "stepgraph/analytics/TakeRef.h"

#include <ostream>

namespace stepgraph {

namespace {
constexpr std::string_view kMirrorSuffix = "#mirror";
}

std::string_view TakeRef::mirrorSuffix() {
  return kMirrorSuffix;
}

std::string TakeRef::name() const {
  return mirrored ? id + std::string(kMirrorSuffix) : id;
}

TakeRef TakeRef::fromName(std::string_view name) {
  const bool mirrored = name.size() > kMirrorSuffix.size() &&
                        name.substr(name.size() - kMirrorSuffix.size()) == kMirrorSuffix;
  if (mirrored) name.remove_suffix(kMirrorSuffix.size());
  return {std::string(name), mirrored};
}

std::ostream& operator<<(std::ostream& out, const TakeRef& take) {
  return out << take.name();
}

}  // namespace stepgraph
