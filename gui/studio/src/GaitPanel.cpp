#include "GaitPanel.h"

#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "stepgraph/analytics/GaitSummary.h"

namespace stepgraph::studio {

namespace {

/// The columns: what a gait report's first page shows per step.
struct Column {
  GaitMeasure measure;
  int decimals;
};
constexpr Column kColumns[] = {
    {GaitMeasure::StepLength, 2}, {GaitMeasure::StepWidth, 2}, {GaitMeasure::StepTime, 3},
    {GaitMeasure::Cadence, 0},    {GaitMeasure::StancePct, 0}, {GaitMeasure::DoubleSupportPct, 0},
    {GaitMeasure::Speed, 2},
};

QString valueText(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("\u2013");
}

}  // namespace

GaitPanel::GaitPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  title_ = new QLabel(this);
  title_->setObjectName("gaitTitle");
  title_->setWordWrap(true);
  layout->addWidget(title_);
  table_ = new QTableWidget(this);
  table_->setObjectName("gaitTable");
  QStringList headers{tr("step"), tr("foot")};
  for (const Column& c : kColumns) {
    const GaitMeasureInfo& info = gaitMeasureInfo(c.measure);
    headers << QStringLiteral("%1 (%2)").arg(QString::fromLatin1(info.label),
                                             QString::fromLatin1(info.unit));
  }
  table_->setColumnCount(headers.size());
  table_->setHorizontalHeaderLabels(headers);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    if (quiet_) return;
    const QList<QTableWidgetItem*> selected = table_->selectedItems();
    if (!selected.isEmpty())
      emit stepClicked(table_->item(selected.front()->row(), 0)->data(Qt::UserRole).toInt());
  });
  clear(tr("Select a take: its steps' gait parameters show here."));
}

void GaitPanel::clear(const QString& why) {
  gait_ = {};
  quiet_ = true;
  table_->setRowCount(0);
  quiet_ = false;
  title_->setText(why);
}

void GaitPanel::setGait(const TakeGait& gait, const QString& title) {
  if (gait.empty()) {
    clear(tr("%1: no steps, no gait parameters.").arg(title));
    return;
  }
  gait_ = gait;
  quiet_ = true;
  table_->setRowCount(static_cast<int>(gait.steps.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const GaitStep& s = gait.steps[static_cast<size_t>(row)];
    auto* index = new QTableWidgetItem(QString::number(s.index));
    index->setData(Qt::UserRole, s.index);
    table_->setItem(row, 0, index);
    table_->setItem(row, 1,
                    new QTableWidgetItem(s.leadingFoot == Foot::Left ? tr("left") : tr("right")));
    int col = 2;
    for (const Column& c : kColumns)
      table_->setItem(row, col++,
                      new QTableWidgetItem(valueText(gaitValue(s, c.measure), c.decimals)));
    // Cut by the take's ends: shown, greyed, and left out of the means (as in gait.csv).
    if (!s.complete()) {
      for (int c = 0; c < table_->columnCount(); ++c) {
        table_->item(row, c)->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        table_->item(row, c)->setToolTip(QString::fromStdString(gaitPartialText(s.partial)));
      }
    }
  }
  quiet_ = false;
  const GaitSummary summary = summarizeGait(gait);
  const auto mean = [&](GaitMeasure m, int decimals) {
    return valueText(summary.stats[static_cast<size_t>(m)].mean, decimals);
  };
  title_->setText(tr("%1: %2 steps (%3 complete); means: cadence %4 steps/min, step length %5 m, "
                     "stance %6 %")
                      .arg(title)
                      .arg(gait.steps.size())
                      .arg(summary.completeSteps)
                      .arg(mean(GaitMeasure::Cadence, 0), mean(GaitMeasure::StepLength, 2),
                           mean(GaitMeasure::StancePct, 0)));
}

void GaitPanel::showFrame(int frame) {
  for (const GaitStep& s : gait_.steps) {
    if (frame >= s.startFrame && frame <= s.endFrame) {
      showStep(s.index);
      return;
    }
  }
  showStep(-1);
}

int GaitPanel::rowOfStep(int stepIndex) const {
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, 0)->data(Qt::UserRole).toInt() == stepIndex) return row;
  }
  return -1;
}

void GaitPanel::showStep(int stepIndex) {
  const int row = rowOfStep(stepIndex);
  quiet_ = true;
  if (row < 0) {
    table_->clearSelection();
  } else {
    table_->selectRow(row);
    table_->scrollToItem(table_->item(row, 0));
  }
  quiet_ = false;
}

}  // namespace stepgraph::studio
