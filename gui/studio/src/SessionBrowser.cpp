#include "SessionBrowser.h"

#include <algorithm>

#include <QApplication>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QStyle>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>
#include <functional>

namespace stepgraph::studio {

const char* takeStatusName(TakeStatus status) {
  switch (status) {
    case TakeStatus::Loaded:
      return "loaded";
    case TakeStatus::Warnings:
      return "warnings";
    case TakeStatus::Disagreements:
      return "disagreements";
    case TakeStatus::Dropped:
      return "dropped";
    case TakeStatus::Failed:
      return "failed";
    case TakeStatus::Excluded:
      return "excluded";
  }
  return "?";
}

namespace {

QIcon statusIcon(TakeStatus status) {
  QStyle* style = QApplication::style();
  switch (status) {
    case TakeStatus::Loaded:
      return style->standardIcon(QStyle::SP_DialogApplyButton);
    case TakeStatus::Warnings:
      return style->standardIcon(QStyle::SP_MessageBoxWarning);
    case TakeStatus::Disagreements:
      return style->standardIcon(QStyle::SP_MessageBoxInformation);
    case TakeStatus::Dropped:
      return style->standardIcon(QStyle::SP_DialogCancelButton);
    case TakeStatus::Failed:
      return style->standardIcon(QStyle::SP_MessageBoxCritical);
    case TakeStatus::Excluded:
      return style->standardIcon(QStyle::SP_DialogDiscardButton);
  }
  return {};
}

QString joinDetails(const std::vector<std::string>& details) {
  QStringList lines;
  for (const std::string& d : details) lines << QString::fromStdString(d).toHtmlEscaped();
  return lines.join(QStringLiteral("<br>"));
}

QString transitionText(const std::string& origin, const std::string& target) {
  return QString::fromStdString(origin) + QStringLiteral(" \u2192 ") +
         QString::fromStdString(target);
}

}  // namespace

SessionBrowser::SessionBrowser(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  title_ = new QLabel(this);
  title_->setObjectName("sessionTitle");
  title_->setWordWrap(true);
  filter_ = new QLineEdit(this);
  filter_->setObjectName("sessionFilter");
  filter_->setPlaceholderText(tr("Filter takes..."));
  filter_->setClearButtonEnabled(true);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("sessionTree");
  tree_->setColumnCount(2);
  tree_->setIndentation(14);  // three levels deep in a 230 px dock
  // A cut name keeps its end, so a take and its " (mirrored)" copy still differ.
  tree_->setTextElideMode(Qt::ElideMiddle);
  tree_->setHeaderLabels({tr("Session"), tr("Status")});
  // Names first: the status column is a summary (its tooltip has the details).
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::Interactive);
  tree_->header()->resizeSection(1, 140);
  tree_->setUniformRowHeights(true);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  layout->addWidget(title_);
  layout->addWidget(filter_);
  layout->addWidget(tree_, 1);
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &SessionBrowser::onSelectionChanged);
  // Takes are excluded (and included again) from their context menu.
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(tree_, &QTreeWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    QTreeWidgetItem* item = tree_->itemAt(pos);
    const std::optional<TakeRef> take = takeOf(item);
    if (!take) return;
    QMenu menu(this);
    if (item->data(0, ExcludedRole).toBool()) {
      menu.addAction(tr("Include Take Again"), this,
                     [this, take] { emit includeRequested(*take); });
    } else {
      menu.addAction(tr("Exclude Take..."), this, [this, take] { emit excludeRequested(*take); });
    }
    menu.exec(tree_->viewport()->mapToGlobal(pos));
  });
  connect(filter_, &QLineEdit::textChanged, this, &SessionBrowser::applyFilter);
  clear();
}

void SessionBrowser::clear(const QString& message) {
  quiet_ = true;
  tree_->clear();
  quiet_ = false;
  title_->setText(message.isEmpty()
                      ? tr("No session. Open a manifest, a folder or motion files (File > Open), "
                           "or drop them here.")
                      : message);
}

QTreeWidgetItem* SessionBrowser::addTake(QTreeWidgetItem* parent, const TakeRow& row,
                                         const TransitionRow* transition) {
  auto* item = new QTreeWidgetItem(parent);
  item->setText(0, QString::fromStdString(row.label));
  item->setText(1, QString::fromStdString(row.summary));
  item->setIcon(1, statusIcon(row.status));
  item->setData(0, KindRole, TakeItem);
  item->setData(0, TakeRole, QString::fromStdString(row.take.name()));
  item->setData(0, TakeRefRole, QVariant::fromValue(row.take));
  item->setData(0, ExcludedRole, row.status == TakeStatus::Excluded);
  if (transition) {
    item->setData(0, OriginRole, QString::fromStdString(transition->origin));
    item->setData(0, TargetRole, QString::fromStdString(transition->target));
  }
  QString tip = QStringLiteral("<b>%1</b><br>%2 steps, %3")
                    .arg(QString::fromStdString(row.take.name()).toHtmlEscaped())
                    .arg(row.stepCount)
                    .arg(QString::fromLatin1(takeStatusName(row.status)));
  if (!row.details.empty()) tip += QStringLiteral("<br>") + joinDetails(row.details);
  item->setToolTip(0, tip);
  item->setToolTip(1, tip);
  if (row.status == TakeStatus::Dropped || row.status == TakeStatus::Excluded)
    item->setForeground(0, QBrush(Qt::gray));
  if (row.status == TakeStatus::Excluded) {
    QFont font = item->font(0);
    font.setStrikeOut(true);
    item->setFont(0, font);
  }
  return item;
}

QTreeWidgetItem* SessionBrowser::addTransition(QTreeWidgetItem* parent, const TransitionRow& row) {
  auto* item = new QTreeWidgetItem(parent);
  item->setText(0, transitionText(row.origin, row.target));
  item->setText(1, QString::fromStdString(row.note));
  item->setToolTip(0, QString::fromStdString(row.tooltip));
  item->setToolTip(1, QString::fromStdString(row.tooltip));
  item->setData(0, KindRole, TransitionItem);
  item->setData(0, OriginRole, QString::fromStdString(row.origin));
  item->setData(0, TargetRole, QString::fromStdString(row.target));
  QFont font = item->font(0);
  font.setBold(true);
  item->setFont(0, font);
  for (const TakeRow& take : row.takes) addTake(item, take, &row);
  return item;
}

void SessionBrowser::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  fitColumns();
}

void SessionBrowser::fitColumns() {
  // The status column as wide as its longest text, but never more than two fifths of the tree: the
  // names keep the rest (a cut status has its tooltip; a cut name hides which take it is).
  constexpr int kStatusMinPx = 80;
  const int half = std::max(kStatusMinPx, tree_->viewport()->width() * 2 / 5);
  int widest = 0;
  const int iconPx = tree_->style()->pixelMetric(QStyle::PM_SmallIconSize);
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    const int textPx = tree_->fontMetrics().horizontalAdvance((*it)->text(1));
    widest = std::max(widest, textPx + ((*it)->icon(1).isNull() ? 0 : iconPx + 4));
  }
  tree_->header()->resizeSection(1, std::clamp(widest + 12, kStatusMinPx, half));
}

void SessionBrowser::setTree(const SessionTree& tree, const QString& title) {
  quiet_ = true;
  tree_->clear();
  for (const ParticipantRow& participant : tree.participants) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(0, QString::fromStdString(participant.name));
    int takes = 0;
    for (const auto& t : participant.transitions) takes += static_cast<int>(t.takes.size());
    item->setText(
        1, tr("%n transition(s)", nullptr, static_cast<int>(participant.transitions.size())));
    item->setData(0, KindRole, ParticipantItem);
    item->setIcon(0, style()->standardIcon(QStyle::SP_DirIcon));
    for (const TransitionRow& transition : participant.transitions) addTransition(item, transition);
    if (!participant.otherTakes.empty()) {
      auto* group = new QTreeWidgetItem(item);
      group->setText(0, tr("no transition"));
      group->setText(1, tr("%n take(s)", nullptr, static_cast<int>(participant.otherTakes.size())));
      group->setData(0, KindRole, GroupItem);
      group->setToolTip(0, tr("Takes whose steps belong to no transition (steady locomotion): "
                              "they still give step clips and velocity bounds."));
      for (const TakeRow& take : participant.otherTakes) addTake(group, take, nullptr);
    }
    item->setExpanded(true);
  }
  if (!tree.derived.empty()) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(0, tr("Derived transitions"));
    item->setText(1, tr("%n graph(s)", nullptr, static_cast<int>(tree.derived.size())));
    item->setData(0, KindRole, GroupItem);
    item->setToolTip(0, tr("Inverse transitions built by inverting a measured graph "
                           "(the paper's Table I asterisks)."));
    for (const TransitionRow& transition : tree.derived) addTransition(item, transition);
  }
  if (!tree.failures.empty()) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(0, tr("Failed to load"));
    item->setText(1, tr("%n file(s)", nullptr, static_cast<int>(tree.failures.size())));
    item->setIcon(1, statusIcon(TakeStatus::Failed));
    item->setData(0, KindRole, GroupItem);
    item->setForeground(0, QBrush(QColor(0xb0, 0x00, 0x20)));
    for (const FailureRow& failure : tree.failures) {
      auto* child = new QTreeWidgetItem(item);
      child->setText(0, QString::fromStdString(failure.file));
      child->setText(1, QString::fromStdString(failure.summary));
      child->setIcon(1, statusIcon(TakeStatus::Failed));
      child->setData(0, KindRole, FailureItem);
      child->setToolTip(0, QString::fromStdString(failure.message));
      child->setToolTip(1, QString::fromStdString(failure.message));
    }
    item->setExpanded(true);
  }
  quiet_ = false;
  title_->setText(title);
  applyFilter(filter_->text());
  fitColumns();
}

QTreeWidgetItem* SessionBrowser::findTransition(const QString& origin,
                                                const QString& target) const {
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    QTreeWidgetItem* item = *it;
    if (item->data(0, KindRole).toInt() == TransitionItem &&
        item->data(0, OriginRole).toString() == origin &&
        item->data(0, TargetRole).toString() == target)
      return item;
  }
  return nullptr;
}

std::optional<TakeRef> SessionBrowser::takeOf(const QTreeWidgetItem* item) {
  if (!item || item->data(0, KindRole).toInt() != TakeItem) return std::nullopt;
  return item->data(0, TakeRefRole).value<TakeRef>();
}

QTreeWidgetItem* SessionBrowser::findTake(const TakeRef& take, const QString& origin,
                                          const QString& target) const {
  QTreeWidgetItem* any = nullptr;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    QTreeWidgetItem* item = *it;
    if (takeOf(item) != take) continue;
    if (origin.isEmpty() || (item->data(0, OriginRole).toString() == origin &&
                             item->data(0, TargetRole).toString() == target))
      return item;
    if (!any) any = item;
  }
  return any;
}

QList<QTreeWidgetItem*> SessionBrowser::failureItems() const {
  QList<QTreeWidgetItem*> items;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    if ((*it)->data(0, KindRole).toInt() == FailureItem) items << *it;
  }
  return items;
}

bool SessionBrowser::selectTransition(const QString& origin, const QString& target) {
  QTreeWidgetItem* item = findTransition(origin, target);
  if (!item) return false;
  quiet_ = true;
  tree_->setCurrentItem(item);
  tree_->scrollToItem(item);
  quiet_ = false;
  return true;
}

bool SessionBrowser::selectTake(const TakeRef& take, const QString& origin, const QString& target) {
  QTreeWidgetItem* item = findTake(take, origin, target);
  if (!item) return false;
  quiet_ = true;
  tree_->setCurrentItem(item);
  tree_->scrollToItem(item);
  quiet_ = false;
  return true;
}

void SessionBrowser::onSelectionChanged() {
  if (quiet_) return;
  const QList<QTreeWidgetItem*> selected = tree_->selectedItems();
  if (selected.isEmpty()) return;
  QTreeWidgetItem* item = selected.front();
  const QString origin = item->data(0, OriginRole).toString();
  const QString target = item->data(0, TargetRole).toString();
  switch (item->data(0, KindRole).toInt()) {
    case TransitionItem:
      emit transitionSelected(origin, target);
      break;
    case TakeItem:
      emit takeSelected(*takeOf(item), origin, target);
      break;
    default:
      break;
  }
}

void SessionBrowser::applyFilter(const QString& text) {
  const QString needle = text.trimmed();
  // Show a take when it matches; show a parent when any child is shown.
  std::function<bool(QTreeWidgetItem*)> visit = [&](QTreeWidgetItem* item) {
    bool anyChild = false;
    for (int i = 0; i < item->childCount(); ++i) anyChild |= visit(item->child(i));
    const bool self = needle.isEmpty() || item->text(0).contains(needle, Qt::CaseInsensitive) ||
                      item->text(1).contains(needle, Qt::CaseInsensitive);
    const bool leaf = item->childCount() == 0;
    const bool show = leaf ? self : (anyChild || self);
    item->setHidden(!show);
    // What matched is shown, not left inside a collapsed transition ("disagree" found takes
    // whose rows stayed folded away).
    if (!needle.isEmpty() && anyChild) item->setExpanded(true);
    return show;
  };
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) visit(tree_->topLevelItem(i));
}

}  // namespace stepgraph::studio
