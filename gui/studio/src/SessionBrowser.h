#pragma once
// The session browser: a tree of participant > transition > take with each take's status
// (loaded, warnings, classification disagreements, dropped, excluded by the annotations) and, at
// the end, every file that failed to load with its error. A take's context menu excludes it
// from the analysis (with a reason) or includes it again.

#include <QMetaType>
#include <QWidget>
#include <optional>

#include "SessionTree.h"
#include "stepgraph/analytics/TakeRef.h"

// Takes travel as TakeRef in the studio's signals and item data, never as their spelling.
Q_DECLARE_METATYPE(stepgraph::TakeRef)

class QLabel;
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace stepgraph::studio {

class SessionBrowser : public QWidget {
  Q_OBJECT
 public:
  enum Kind { ParticipantItem = 1, TransitionItem, TakeItem, FailureItem, GroupItem };
  /// TakeRole: the take's name as outputs spell it (text); TakeRefRole: the TakeRef itself.
  enum Role {
    KindRole = Qt::UserRole + 1,
    OriginRole,
    TargetRole,
    TakeRole,
    ExcludedRole,
    TakeRefRole
  };

  explicit SessionBrowser(QWidget* parent = nullptr);

  void setTree(const SessionTree& tree, const QString& title);
  void clear(const QString& message = {});
  QTreeWidget* tree() const { return tree_; }

  /// Selects (and scrolls to) a node without emitting the selection signals.
  bool selectTransition(const QString& origin, const QString& target);
  bool selectTake(const TakeRef& take, const QString& origin, const QString& target);
  /// The item of a take (under the given transition, or the first one anywhere).
  QTreeWidgetItem* findTake(const TakeRef& take, const QString& origin = {},
                            const QString& target = {}) const;
  /// The take an item shows (nullopt for other items).
  static std::optional<TakeRef> takeOf(const QTreeWidgetItem* item);
  QTreeWidgetItem* findTransition(const QString& origin, const QString& target) const;
  QList<QTreeWidgetItem*> failureItems() const;

 signals:
  void transitionSelected(const QString& origin, const QString& target);
  /// origin/target are empty for a take outside every transition.
  void takeSelected(const stepgraph::TakeRef& take, const QString& origin, const QString& target);
  /// A take's context menu: exclude it (the window asks the reason), include it again.
  void excludeRequested(const stepgraph::TakeRef& take);
  void includeRequested(const stepgraph::TakeRef& take);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fitColumns();
  void onSelectionChanged();
  void applyFilter(const QString& text);
  QTreeWidgetItem* addTake(QTreeWidgetItem* parent, const TakeRow& row, const TransitionRow* t);
  QTreeWidgetItem* addTransition(QTreeWidgetItem* parent, const TransitionRow& row);

  QLabel* title_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  bool quiet_ = false;
};

}  // namespace stepgraph::studio
