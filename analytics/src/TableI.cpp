#include "stepgraph/analytics/TableI.h"

#include <algorithm>

namespace stepgraph {

namespace {

struct ActionInfo {
  const char* name;
  double nominalSpeedMps;  ///< negative: jump-like, no nominal speed
  int captureRank;         ///< measured direction: lower rank -> higher rank
};

// Nominal speeds are typical horizontal root speeds of the gaits (README of the shared takes:
// walks 1.0-1.7 m/s, runs 2.6-4.5 m/s); stairs are slow horizontally and equal to each other.
// The capture rank orders actions the way a capture session naturally records transitions:
// from rest or a slower gait into a faster one, and towards an event (stairs, a jump, a stop).
constexpr ActionInfo kActions[] = {
    {"stand", 0.0, 0}, {"walk", 1.3, 1},      {"jog", 2.7, 2},         {"run", 3.8, 3},
    {"jump", -1.0, 6}, {"stairs_up", 0.5, 4}, {"stairs_down", 0.5, 5}, {"stop", 0.0, 7},
};
constexpr ActionInfo kExtraActions[] = {{"hop", -1.0, 6}};

const ActionInfo* findAction(const std::string& name) {
  for (const auto& a : kActions) {
    if (name == a.name) return &a;
  }
  for (const auto& a : kExtraActions) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

}  // namespace

const std::vector<std::string>& TableI::actions() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& a : kActions) out.emplace_back(a.name);
    return out;
  }();
  return names;
}

bool isJumpLike(const std::string& action) {
  const ActionInfo* a = findAction(action);
  return a && a->nominalSpeedMps < 0.0;
}

std::optional<double> nominalActionSpeedMps(const std::string& action) {
  const ActionInfo* a = findAction(action);
  if (!a || a->nominalSpeedMps < 0.0) return std::nullopt;
  return a->nominalSpeedMps;
}

std::optional<TableIEntry> TableI::ruleEntry(const std::string& origin, const std::string& target) {
  const ActionInfo* o = findAction(origin);
  const ActionInfo* t = findAction(target);
  if (!o || !t || origin == target) return std::nullopt;
  TableIEntry e;
  e.origin = origin;
  e.target = target;
  if (o->nominalSpeedMps < 0.0 || t->nominalSpeedMps < 0.0) {
    // Take-off and landing both brake the horizontal root speed on the contact next to the
    // flight: the minimum is the one well-defined event of a jump transition.
    e.extreme = KeyExtreme::Min;
  } else if (t->nominalSpeedMps > o->nominalSpeedMps) {
    e.extreme = KeyExtreme::Max;  // accelerating: the step where the faster gait peaks
  } else {
    // Decelerating, or equal speeds (stairs up to down turns at the top; stand/stop): the
    // transition passes through its slowest step.
    e.extreme = KeyExtreme::Min;
  }
  e.derived = o->captureRank > t->captureRank;
  return e;
}

TableI TableI::paperDefault() {
  TableI table;
  for (const auto& o : actions()) {
    for (const auto& t : actions()) {
      if (o == t) continue;
      table.set(*ruleEntry(o, t));
    }
  }
  return table;
}

std::optional<TableIEntry> TableI::lookup(const std::string& origin,
                                          const std::string& target) const {
  const auto it = cells_.find({origin, target});
  if (it == cells_.end()) return std::nullopt;
  return it->second;
}

TableIEntry TableI::resolve(const std::string& origin, const std::string& target,
                            bool* fromTable) const {
  if (auto e = lookup(origin, target)) {
    if (fromTable) *fromTable = true;
    return *e;
  }
  if (fromTable) *fromTable = false;
  if (auto e = ruleEntry(origin, target)) return *e;
  TableIEntry e;
  e.origin = origin;
  e.target = target;
  e.extreme = KeyExtreme::Max;
  return e;
}

void TableI::set(const TableIEntry& entry) {
  cells_[{entry.origin, entry.target}] = entry;
}

bool TableI::erase(const std::string& origin, const std::string& target) {
  return cells_.erase({origin, target}) > 0;
}

std::vector<TableIEntry> TableI::entries() const {
  std::vector<TableIEntry> out;
  out.reserve(cells_.size());
  for (const auto& kv : cells_) out.push_back(kv.second);
  return out;
}

bool keyExtremeFromName(const std::string& name, KeyExtreme& out) {
  if (name == "max") {
    out = KeyExtreme::Max;
    return true;
  }
  if (name == "min") {
    out = KeyExtreme::Min;
    return true;
  }
  return false;
}

}  // namespace stepgraph
