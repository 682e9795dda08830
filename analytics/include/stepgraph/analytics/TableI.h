#pragma once
// The paper's Table I: for each (origin, target) transition, whether the key step sits at the
// root velocity's maximum or its minimum, and whether the cell is measured or derived by
// inverting the opposite transition (the asterisked cells). The paper's numbers are not
// available to us; paperDefault() encodes a documented rule (docs/method.md, "Table I") and the
// config may override any cell.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/TransitionGraph.h"

namespace stepgraph {

struct TableIEntry {
  std::string origin, target;
  KeyExtreme extreme = KeyExtreme::Max;
  bool derived = false;  ///< asterisked: the paper derives this cell by inversion
};

class TableI {
 public:
  /// The eight actions of the built-in table, in display order.
  static const std::vector<std::string>& actions();

  /// The built-in table: every ordered pair of distinct actions() (56 cells).
  static TableI paperDefault();

  /// The rule behind paperDefault(), usable for labels outside the table ("hop"): nullopt when
  /// either action has no nominal speed (an unknown label).
  static std::optional<TableIEntry> ruleEntry(const std::string& origin, const std::string& target);

  /// The cell, or nullopt when absent.
  std::optional<TableIEntry> lookup(const std::string& origin, const std::string& target) const;

  /// The cell, else the rule, else Max (never fails). `fromTable` tells which applied.
  TableIEntry resolve(const std::string& origin, const std::string& target,
                      bool* fromTable = nullptr) const;

  /// Adds or replaces a cell (config overrides).
  void set(const TableIEntry& entry);
  bool erase(const std::string& origin, const std::string& target);

  std::vector<TableIEntry> entries() const;  ///< ordered by (origin, target)
  size_t size() const { return cells_.size(); }

 private:
  std::map<std::pair<std::string, std::string>, TableIEntry> cells_;
};

/// "max" / "min" -> KeyExtreme; false on anything else.
bool keyExtremeFromName(const std::string& name, KeyExtreme& out);

/// Nominal horizontal speed (m/s) the default rule ranks actions by; nullopt for labels it does
/// not know. Jump-like actions (jump, hop) have none: they follow their own rule.
std::optional<double> nominalActionSpeedMps(const std::string& action);
bool isJumpLike(const std::string& action);

}  // namespace stepgraph
