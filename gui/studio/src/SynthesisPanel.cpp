#include "SynthesisPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

#include "VelocityControl.h"

namespace stepgraph::studio {

SynthesisPanel::SynthesisPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout();
  originBox_ = new QComboBox(this);
  originBox_->setObjectName("originBox");
  targetBox_ = new QComboBox(this);
  targetBox_->setObjectName("targetBox");
  // Origin and target on one row ("run -> stop"): a row less for a short window.
  auto* pair = new QHBoxLayout();
  pair->addWidget(originBox_, 1);
  pair->addWidget(new QLabel(QStringLiteral("\u2192"), this));
  pair->addWidget(targetBox_, 1);
  originBox_->setToolTip(tr("Origin action"));
  targetBox_->setToolTip(tr("Target action"));
  form->addRow(tr("Transition"), pair);
  pairNote_ = new QLabel(this);
  pairNote_->setWordWrap(true);
  pairNote_->setEnabled(false);
  form->addRow(pairNote_);
  layout->addLayout(form);

  from_ = new VelocityControl(tr("Origin velocity"), this);
  from_->setObjectName("fromVelocity");
  to_ = new VelocityControl(tr("Target velocity"), this);
  to_->setObjectName("toVelocity");
  layout->addWidget(from_);
  layout->addWidget(to_);

  // The request, then the button and the summary, then what is set once (the options, the
  // exports): in a 1024x700 window the button and the summary were below the fold.
  auto* options = new QFormLayout();
  profileBox_ = new QComboBox(this);
  profileBox_->setObjectName("profileBox");
  profileBox_->addItem(tr("endpoint (meets both velocities)"), "endpoint");
  profileBox_->addItem(tr("literal (the paper's eq. 1)"), "literal");
  profileBox_->addItem(tr("linear (baseline ramp)"), "linear");
  options->addRow(tr("Profile"), profileBox_);
  layout->addLayout(options);

  run_ = new QPushButton(tr("Synthesize"), this);
  run_->setObjectName("synthesizeButton");
  run_->setDefault(true);
  layout->addWidget(run_);

  summary_ = new QTextBrowser(this);
  summary_->setObjectName("synthesisSummary");
  summary_->setOpenLinks(false);
  summary_->setMinimumHeight(56);  // three lines: the panel fits a 1024x700 window
  layout->addWidget(summary_, 1);

  live_ = new QCheckBox(tr("Update the preview while dragging"), this);
  live_->setObjectName("liveUpdate");
  live_->setChecked(true);
  beside_ = new QCheckBox(tr("Show the nearest real take beside it"), this);
  beside_->setObjectName("besideNearest");
  layout->addWidget(live_);
  layout->addWidget(beside_);
  auto* buttons = new QHBoxLayout();
  exportBvh_ = new QPushButton(tr("Export BVH..."), this);
  exportBvh_->setObjectName("exportBvhButton");
  exportReport_ = new QPushButton(tr("Export report..."), this);
  exportReport_->setObjectName("exportReportButton");
  buttons->addWidget(exportBvh_);
  buttons->addWidget(exportReport_);
  layout->addLayout(buttons);

  connect(originBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    fillTargets();
    updateBounds();
  });
  connect(targetBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { updateBounds(); });
  connect(from_, &VelocityControl::valueChanged, this,
          [this](double, bool final) { onVelocityChanged(final); });
  connect(to_, &VelocityControl::valueChanged, this,
          [this](double, bool final) { onVelocityChanged(final); });
  connect(profileBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (hasResult_) synthesize();
  });
  connect(run_, &QPushButton::clicked, this, &SynthesisPanel::synthesize);
  connect(beside_, &QCheckBox::toggled, this, &SynthesisPanel::besideNearestChanged);
  connect(exportBvh_, &QPushButton::clicked, this, &SynthesisPanel::exportBvhRequested);
  connect(exportReport_, &QPushButton::clicked, this, &SynthesisPanel::exportReportRequested);
  setTable(nullptr);
}

void SynthesisPanel::setTable(const LookupTable* table) {
  const QString oldOrigin = origin(), oldTarget = target();
  table_ = table;
  // A new table (a re-run analysis) has new graphs: the velocities start from them again.
  defaultsOrigin_.clear(), defaultsTarget_.clear();
  hasResult_ = false;
  exportBvh_->setEnabled(false);
  exportReport_->setEnabled(false);
  summary_->clear();
  fillOrigins();
  if (!oldOrigin.isEmpty()) setTransition(oldOrigin, oldTarget);
  updateBounds();
  const bool usable = table_ != nullptr && !table_->graphs.empty();
  originBox_->setEnabled(usable);
  targetBox_->setEnabled(usable);
  run_->setEnabled(usable);
  if (!usable)
    summary_->setPlainText(table_ ? tr("The lookup table holds no transition graph.")
                                  : tr("Load a session: synthesis uses its lookup table."));
}

void SynthesisPanel::fillOrigins() {
  const QSignalBlocker block(originBox_);
  originBox_->clear();
  if (table_) {
    std::set<std::string> origins;
    for (const auto& entry : table_->graphs) origins.insert(entry.first.first);
    for (const std::string& o : origins) originBox_->addItem(QString::fromStdString(o));
  }
  fillTargets();
}

void SynthesisPanel::fillTargets() {
  const QString previous = target();
  const QSignalBlocker block(targetBox_);
  targetBox_->clear();
  if (!table_) return;
  const std::string o = origin().toStdString();
  for (const auto& [pair, graph] : table_->graphs) {
    if (pair.first != o) continue;
    targetBox_->addItem(
        QString::fromStdString(pair.second) + (graph.derived ? tr(" (derived)") : QString()),
        QString::fromStdString(pair.second));
  }
  const int index = targetBox_->findData(previous);
  if (index >= 0) targetBox_->setCurrentIndex(index);
}

QString SynthesisPanel::origin() const {
  return originBox_->currentText();
}

QString SynthesisPanel::target() const {
  return targetBox_->currentData().toString();
}

bool SynthesisPanel::setTransition(const QString& originName, const QString& targetName) {
  if (!table_ || !table_->findGraph(originName.toStdString(), targetName.toStdString()))
    return false;
  {
    const QSignalBlocker block(originBox_);
    originBox_->setCurrentIndex(originBox_->findText(originName));
  }
  fillTargets();
  {
    const QSignalBlocker block(targetBox_);
    targetBox_->setCurrentIndex(targetBox_->findData(targetName));
  }
  updateBounds();
  return true;
}

void SynthesisPanel::updateBounds() {
  const TransitionGraph* graph =
      table_ ? table_->findGraph(origin().toStdString(), target().toStdString()) : nullptr;
  if (!graph) {
    from_->clearBounds();
    to_->clearBounds();
    pairNote_->clear();
    defaultsOrigin_.clear(), defaultsTarget_.clear();
    return;
  }
  // A newly chosen pair starts from what its own graph measured; the same pair chosen again
  // (the window follows a finished synthesis) keeps the user's velocities. Several pairs share
  // an origin's bounds, so unchanged bounds are no sign of an unchanged pair.
  const bool newPair = origin() != defaultsOrigin_ || target() != defaultsTarget_;
  defaultsOrigin_ = origin(), defaultsTarget_ = target();
  auto bounds = [this, graph, newPair](const std::string& action, VelocityControl* control,
                                       bool originSide) {
    const auto it = table_->bounds.find(action);
    double lo = 0.0, hi = 0.0;
    int count = 0;
    if (it != table_->bounds.end()) {
      lo = it->second.minMps, hi = it->second.maxMps, count = it->second.stepCount;
    } else if (!graph->points.empty()) {
      // No bounds for this action: the graph's own range is all the data says.
      const GraphPoint& p = originSide ? graph->points.front() : graph->points.back();
      lo = p.minMps, hi = p.maxMps, count = p.count;
    }
    control->setBounds(lo, hi, count);
    if (newPair && !graph->points.empty()) {
      const QSignalBlocker block(control);
      control->setValueMps(defaultVelocityMps(*table_, *graph, originSide));
    }
  };
  bounds(graph->origin, from_, true);
  bounds(graph->target, to_, false);
  QString note =
      tr("%1 aligned steps, key step at the velocity %2")
          .arg(graph->points.size())
          .arg(QString::fromLatin1(graph->extreme == KeyExtreme::Max ? "maximum" : "minimum"));
  if (graph->derived)
    note += tr(", derived from %1").arg(QString::fromStdString(graph->derivedFrom));
  pairNote_->setText(note);
}

double SynthesisPanel::defaultVelocityMps(const LookupTable& table, const TransitionGraph& graph,
                                          bool originSide) {
  if (graph.points.empty()) return 0.0;
  const GraphPoint& p = originSide ? graph.points.front() : graph.points.back();
  const auto it = table.bounds.find(originSide ? graph.origin : graph.target);
  if (it == table.bounds.end()) return std::clamp(p.meanMps, p.minMps, p.maxMps);
  return std::clamp(p.meanMps, std::min(it->second.minMps, it->second.maxMps),
                    std::max(it->second.minMps, it->second.maxMps));
}

void SynthesisPanel::setVelocities(std::optional<double> vFromMps, std::optional<double> vToMps) {
  if (vFromMps) {
    const QSignalBlocker block(from_);
    from_->setValueMps(*vFromMps);
  }
  if (vToMps) {
    const QSignalBlocker block(to_);
    to_->setValueMps(*vToMps);
  }
}

bool SynthesisPanel::setProfile(const QString& name) {
  const int index = profileBox_->findData(name);
  if (index < 0) return false;
  const QSignalBlocker block(profileBox_);
  profileBox_->setCurrentIndex(index);
  return true;
}

void SynthesisPanel::setBesideNearest(bool on) {
  beside_->setChecked(on);
}
bool SynthesisPanel::besideNearest() const {
  return beside_->isChecked();
}
bool SynthesisPanel::liveUpdate() const {
  return live_->isChecked();
}

std::optional<SynthesisRequest> SynthesisPanel::request() const {
  if (!table_ || !table_->findGraph(origin().toStdString(), target().toStdString()))
    return std::nullopt;
  SynthesisRequest request;
  request.origin = origin().toStdString();
  request.target = target().toStdString();
  request.vFromMps = from_->valueMps();
  request.vToMps = to_->valueMps();
  request.profile = profileKindFromName(profileBox_->currentData().toString().toStdString())
                        .value_or(ProfileKind::Endpoint);
  // The controls already hold velocities inside the bounds; clamping only absorbs the spin
  // box's rounding at the edges.
  request.clamp = true;
  return request;
}

void SynthesisPanel::synthesize() {
  if (const auto r = request()) emit synthesizeRequested(*r, true);
}

void SynthesisPanel::onVelocityChanged(bool final) {
  // Changing a velocity re-synthesises once there is a preview to update; dragging a slider
  // does so continuously unless live updates are off.
  if (!hasResult_) return;
  if (!final && !live_->isChecked()) return;
  if (const auto r = request()) emit synthesizeRequested(*r, final);
}

void SynthesisPanel::showResult(const QString& summaryHtml) {
  hasResult_ = true;
  exportBvh_->setEnabled(true);
  exportReport_->setEnabled(true);
  summary_->setHtml(summaryHtml);
}

void SynthesisPanel::showError(const QString& message) {
  summary_->setHtml(QStringLiteral("<p style='color:#b00020'><b>%1</b></p><p>%2</p>")
                        .arg(tr("Synthesis failed"), message.toHtmlEscaped()));
}

void SynthesisPanel::setBusy(bool busy) {
  run_->setText(busy ? tr("Synthesizing...") : tr("Synthesize"));
}

}  // namespace stepgraph::studio
