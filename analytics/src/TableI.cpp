#include "stepgraph/analytics/TableI.h"

#include <algorithm>

namespace stepgraph {

namespace {

// The paper's Table I as printed (../shared/paper, section III.A): row = origin, column =
// target, '*' = not measured, derived from the inverse transition.
struct PaperCell {
  const char* origin;
  const char* target;
  const char* cell;
};
constexpr PaperCell kPaper[] = {
    {"walk", "jog", "max"},     {"walk", "run", "max"},     {"walk", "stairs", "min"},
    {"walk", "jump", "max"},    {"jog", "walk", "min*"},    {"jog", "run", "max"},
    {"jog", "stairs", "min"},   {"jog", "jump", "max"},     {"run", "walk", "min*"},
    {"run", "jog", "min*"},     {"run", "stairs", "min"},   {"run", "jump", "min"},
    {"stairs", "walk", "min*"}, {"stairs", "jog", "max*"},  {"stairs", "run", "max*"},
    {"stairs", "jump", "max"},  {"jump", "walk", "min*"},   {"jump", "jog", "min*"},
    {"jump", "run", "max*"},    {"jump", "stairs", "min*"},
};

// The paper's name for an action: stairs_up and stairs_down are both "stair stepping", and a
// hop is a (one-legged) jump. Empty for labels the paper does not know (stand, stop, ...).
std::string paperAction(const std::string& action) {
  if (action == "walk" || action == "jog" || action == "run" || action == "jump") return action;
  if (action == "hop") return "jump";
  if (action == "stairs_up" || action == "stairs_down") return "stairs";
  return {};
}

bool knownAction(const std::string& action) {
  return !paperAction(action).empty() || isRestAction(action);
}

}  // namespace

const std::vector<std::string>& TableI::actions() {
  static const std::vector<std::string> names = {"stand", "walk",      "jog",         "run",
                                                 "jump",  "stairs_up", "stairs_down", "stop"};
  return names;
}

bool isRestAction(const std::string& action) {
  return action == "stand" || action == "stop";
}

std::optional<TableIEntry> TableI::paperEntry(const std::string& origin,
                                              const std::string& target) {
  const std::string o = paperAction(origin);
  const std::string t = paperAction(target);
  if (o.empty() || t.empty() || o == t) return std::nullopt;
  for (const PaperCell& c : kPaper) {
    if (o != c.origin || t != c.target) continue;
    TableIEntry e;
    e.origin = origin;
    e.target = target;
    const std::string cell = c.cell;
    e.extreme = cell.rfind("max", 0) == 0 ? KeyExtreme::Max : KeyExtreme::Min;
    e.derived = cell.back() == '*';
    return e;
  }
  return std::nullopt;
}

bool TableI::isPaperCell(const std::string& origin, const std::string& target) {
  return paperEntry(origin, target).has_value();
}

std::optional<TableIEntry> TableI::ruleEntry(const std::string& origin, const std::string& target) {
  if (origin == target || !knownAction(origin) || !knownAction(target)) return std::nullopt;
  if (isPaperCell(origin, target)) return std::nullopt;
  TableIEntry e;
  e.origin = origin;
  e.target = target;
  if (isRestAction(origin) || isRestAction(target)) {
    // From or to rest: the rest step (the step out of standing, or the step into it) is the
    // slowest of the transition and the one event every take of it shares. Starts (from stand)
    // and stops (to stop) are measured; the opposite directions are derived.
    e.extreme = KeyExtreme::Min;
    e.derived = target == "stand" || origin == "stop";
    return e;
  }
  const std::string o = paperAction(origin);
  const std::string t = paperAction(target);
  if (o == "stairs" && t == "stairs") {
    // Up then down turns at the top, down then up at the bottom: the turn is the slowest step.
    e.extreme = KeyExtreme::Min;
    e.derived = origin == "stairs_down";
    return e;
  }
  if (o == "jump" && t == "jump") {
    // jump <-> hop: both airborne; the landing between them brakes.
    e.extreme = KeyExtreme::Min;
    e.derived = origin == "hop";
    return e;
  }
  return std::nullopt;
}

TableI TableI::paperDefault() {
  TableI table;
  for (const auto& o : actions()) {
    for (const auto& t : actions()) {
      if (o == t) continue;
      if (auto paper = paperEntry(o, t)) {
        table.set(*paper);
      } else if (auto rule = ruleEntry(o, t)) {
        table.set(*rule);
      }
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
  if (auto e = paperEntry(origin, target)) return *e;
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
