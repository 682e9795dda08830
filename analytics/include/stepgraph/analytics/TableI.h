#pragma once
// The paper's Table I: for each (origin, target) transition, whether the key step sits at the
// root velocity's maximum or its minimum, and whether the cell was measured or derived by
// inverting the opposite transition (the paper's asterisks). Rows are the origin, columns the
// target (../shared/paper/README.md explains why the printed "To / From" header reads so).
//
// paperDefault() holds the paper's 20 cells verbatim, with "stair stepping" standing for both
// stairs_up and stairs_down, plus the project's extensions, each marked as such: transitions
// from or to rest (stand, stop) and between stairs_up and stairs_down, which the paper does not
// measure (docs/method.md, "Table I"). The config may override any cell.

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

  /// The paper's cells (stair stepping expanded to stairs_up and stairs_down) and the
  /// extension cells for every other ordered pair of actions() (56 cells).
  static TableI paperDefault();

  /// The cell as the paper prints it, for the paper's own actions (walk, jog, run, jump, and
  /// stairs_up/stairs_down as "stair stepping"); nullopt for any other pair.
  static std::optional<TableIEntry> paperEntry(const std::string& origin,
                                               const std::string& target);
  /// Whether (origin, target) is one of the paper's cells (false: an extension or unknown).
  static bool isPaperCell(const std::string& origin, const std::string& target);

  /// The extension rule, for pairs the paper does not hold: any transition from or to rest
  /// (stand, stop) keys on the min, the rest step, measured from stand and towards stop;
  /// stairs_up <-> stairs_down keys on the min (the turn), measured upwards first; hop reads as
  /// jump. nullopt when either label is unknown or the pair is a paper cell.
  static std::optional<TableIEntry> ruleEntry(const std::string& origin, const std::string& target);

  /// The cell, or nullopt when absent.
  std::optional<TableIEntry> lookup(const std::string& origin, const std::string& target) const;

  /// The cell, else the paper's cell, else the rule, else Max (never fails). `fromTable`
  /// tells whether the table itself held the cell.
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

/// Whether the label is a rest action: stand (before moving) or stop (after).
bool isRestAction(const std::string& action);

}  // namespace stepgraph
