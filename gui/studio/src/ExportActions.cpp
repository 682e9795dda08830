#include "ExportActions.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <stdexcept>

#include "ChartPanels.h"
#include "PlaybackPanel.h"
#include "StudioController.h"
#include "StudioSettings.h"
#include "Timeline.h"

namespace stepgraph::studio {

ExportActions::ExportActions(StudioController* controller, StudioSettings& settings,
                             StepBarsPanel* bars, VelocityBandPanel* band, PlaybackPanel* playback,
                             WindowStatus status, QObject* parent)
    : QObject(parent),
      controller_(controller),
      settings_(settings),
      bars_(bars),
      band_(band),
      playback_(playback),
      status_(status) {
  saveTable_ = new QAction(tr("&Save Lookup Table..."), this);
  connect(saveTable_, &QAction::triggered, this, &ExportActions::exportTableDialog);
  exportBars_ = new QAction(tr("Step Bars Figure (PNG, TIFF, SVG, PDF, EPS)..."), this);
  connect(exportBars_, &QAction::triggered, this, [this] { exportChartDialog(Chart::StepBars); });
  exportBand_ = new QAction(tr("Velocity Band Figure (PNG, TIFF, SVG, PDF, EPS)..."), this);
  // Figures of a transition's graph: off while none is selected (a session without graphs).
  exportBars_->setObjectName("exportBarsAction");
  exportBand_->setObjectName("exportBandAction");
  for (QAction* a : {exportBars_, exportBand_})
    a->setStatusTip(tr("A figure of the selected transition graph"));
  connect(exportBand_, &QAction::triggered, this,
          [this] { exportChartDialog(Chart::VelocityBand); });
  exportFrame_ = new QAction(tr("Current 3D Frame (PNG)..."), this);
  connect(exportFrame_, &QAction::triggered, this, &ExportActions::exportFrameDialog);
  exportBvh_ = new QAction(tr("Synthesised Motion (BVH)..."), this);
  connect(exportBvh_, &QAction::triggered, this, &ExportActions::exportBvhDialog);
  exportReport_ = new QAction(tr("Synthesis Report (JSON)..."), this);
  connect(exportReport_, &QAction::triggered, this, &ExportActions::exportReportDialog);
  exportOutputs_ = new QAction(
      tr("Analysis Outputs (lookup.json, steps.csv, graphs.csv, gait.csv, report.md)..."), this);
  connect(exportOutputs_, &QAction::triggered, this, &ExportActions::exportOutputsDialog);
}

void ExportActions::fillExportMenu(QMenu* menu) const {
  menu->addAction(exportBars_);
  menu->addAction(exportBand_);
  menu->addAction(exportFrame_);
  menu->addSeparator();
  menu->addAction(exportBvh_);
  menu->addAction(exportReport_);
  menu->addAction(exportOutputs_);
}

QList<QAction*> ExportActions::sessionActions() const {
  return {saveTable_, exportBars_, exportBand_, exportFrame_, exportOutputs_};
}

QList<QAction*> ExportActions::graphActions() const {
  return {exportBars_, exportBand_};
}

views::FigureOptions ExportActions::figureOptions(Chart chart) const {
  views::FigureOptions o;
  o.from = controller_->selectedOrigin().toStdString();
  o.to = controller_->selectedTarget().toStdString();
  if (chart == Chart::StepBars) {
    o.kind = views::FigureKind::Bars;
    o.mirrors = bars_->view().options().mirrors;
    o.panels = bars_->view().options().panels;
  } else {
    o.kind = views::FigureKind::Bands;
    const views::VelocityBandOptions& shown = band_->view().options();
    o.mirrors = shown.mirrors;
    o.showStd = shown.showStd;
    o.showTakes = shown.showTakes;
    o.showMinMax = shown.showMinMax;
  }
  return o;
}

void ExportActions::exportChart(Chart chart, const QString& path) const {
  // An input is refused as such, whatever its extension (report.md is no figure format either).
  controller_->refuseOverwritingInputs(path);
  views::FigureOptions o = figureOptions(chart);
  o.format = views::exportFormatFor(path.toStdString());
  exportFigure(chart, o, path, false);
}

void ExportActions::exportFigure(Chart chart, const views::FigureOptions& options,
                                 const QString& path, bool overlay) const {
  const ChartPanel* panel =
      chart == Chart::StepBars ? static_cast<ChartPanel*>(bars_) : static_cast<ChartPanel*>(band_);
  const TransitionGraph* graph = controller_->selectedGraph();
  if (!panel->hasGraph() || !graph)
    throw std::runtime_error("no transition selected: nothing to export");
  controller_->refuseOverwritingInputs(path);
  std::optional<views::SynthesisOverlay> drawn;
  const std::shared_ptr<const SynthesisOutcome> synthesis = controller_->synthesis();
  if (overlay && synthesis && synthesis->overlay && synthesis->request.origin == options.from &&
      synthesis->request.target == options.to)
    drawn = synthesis->overlay;
  views::renderFigure(options, {*graph}, drawn, path.toStdString());
}

FigureExportDialog::Context ExportActions::figureContext(Chart chart) const {
  FigureExportDialog::Context c;
  c.options = figureOptions(chart);
  if (const std::optional<TakeRef> take = controller_->highlightedTake())
    c.selectedTake = QString::fromStdString(take->name());
  const std::shared_ptr<const SynthesisOutcome> synthesis = controller_->synthesis();
  c.haveOverlay = synthesis && synthesis->overlay && synthesis->request.origin == c.options.from &&
                  synthesis->request.target == c.options.to;
  c.tablePath = lastTablePath_.isEmpty() ? QStringLiteral("lookup.json") : lastTablePath_;
  c.overlayPath = lastReportPath_.isEmpty() ? QStringLiteral("synth_%1_%2.json")
                                                  .arg(QString::fromStdString(c.options.from),
                                                       QString::fromStdString(c.options.to))
                                            : lastReportPath_;
  const QString dir = settings_.value("dirs/export", QDir::homePath()).toString();
  c.outputPath =
      QDir(dir).filePath(QStringLiteral("%1_%2_%3.pdf")
                             .arg(chart == Chart::StepBars ? "bars" : "bands",
                                  controller_->selectedOrigin(), controller_->selectedTarget()));
  return c;
}

void ExportActions::exportFrame(const QString& path, std::optional<views::ImageSize> sizePx) const {
  if (!playback_->hasCharacters()) throw std::runtime_error("nothing shown in the 3D view");
  controller_->refuseOverwritingInputs(path);
  playback_->exportFramePng(path.toStdString(), sizePx);
}

QString ExportActions::askSavePath(const QString& title, const QString& key,
                                   const QString& suggested, const QString& filters) {
  const QString dir = settings_.value("dirs/" + key, QDir::homePath()).toString();
  const QString path =
      QFileDialog::getSaveFileName(status_.window(), title, QDir(dir).filePath(suggested), filters);
  if (!path.isEmpty()) settings_.setValue("dirs/" + key, QFileInfo(path).absolutePath());
  return path;
}

template <typename Fn>
void ExportActions::run(const QString& failure, const QString& path, Fn&& write) {
  try {
    write();
    status_.show(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    status_.error(failure, QString::fromStdString(e.what()));
  }
}

void ExportActions::exportChartDialog(Chart chart) {
  if (!controller_->selectedGraph()) return;
  FigureExportDialog dialog(figureContext(chart), status_.window());
  if (dialog.exec() != QDialog::Accepted) return;
  const QString path = dialog.outputPath();
  if (path.isEmpty()) return;
  settings_.setValue("dirs/export", QFileInfo(path).absolutePath());
  const views::FigureOptions options = dialog.options();
  const bool overlay = dialog.includeOverlay();
  run(tr("Export failed"), path, [&] { exportFigure(chart, options, path, overlay); });
}

void ExportActions::exportTableDialog() {
  const QString path =
      askSavePath(tr("Save lookup table"), "table", "lookup.json", tr("Lookup table (*.json)"));
  if (path.isEmpty()) return;
  run(tr("Saving the lookup table failed"), path, [&] {
    controller_->exportLookupTable(path);
    lastTablePath_ = path;
  });
}

void ExportActions::exportFrameDialog() {
  const QString name =
      QStringLiteral("frame_%1.png").arg(playback_->timeline()->frame(), 6, 10, QLatin1Char('0'));
  const QString path = askSavePath(tr("Export 3D frame"), "export", name, tr("PNG (*.png)"));
  if (path.isEmpty()) return;
  // Any size, not only the view's (a slide, a paper's column): the view's is the default.
  const views::ImageSize shown = playback_->viewSizePx();
  bool ok = false;
  const QString text = QInputDialog::getText(
      status_.window(), tr("Export 3D frame"),
      tr("Size in pixels, WIDTHxHEIGHT (16 to 16384 each; the view is %1x%2):")
          .arg(shown.widthPx)
          .arg(shown.heightPx),
      QLineEdit::Normal, QStringLiteral("%1x%2").arg(shown.widthPx).arg(shown.heightPx), &ok);
  if (!ok) return;
  const std::optional<views::ImageSize> size = views::parseImageSize(text.trimmed().toStdString());
  if (!size) {
    status_.error(tr("Export failed"),
                  tr("'%1' is not a size (expected WIDTHxHEIGHT, e.g. 1920x1080, 16 to 16384 "
                     "each)")
                      .arg(text));
    return;
  }
  run(tr("Export failed"), path, [&] { exportFrame(path, size); });
}

void ExportActions::exportBvhDialog() {
  if (!controller_->haveSynthesis()) return;
  const SynthesisRequest& request = controller_->synthesis()->request;
  const QString name =
      QStringLiteral("synth_%1_%2.bvh")
          .arg(QString::fromStdString(request.origin), QString::fromStdString(request.target));
  const QString path =
      askSavePath(tr("Export synthesised motion"), "synthesis", name, tr("BVH (*.bvh)"));
  if (path.isEmpty()) return;
  run(tr("Export failed"), path, [&] { controller_->exportSynthesisBvh(path); });
}

void ExportActions::exportReportDialog() {
  if (!controller_->haveSynthesis()) return;
  const SynthesisRequest& request = controller_->synthesis()->request;
  const QString name =
      QStringLiteral("synth_%1_%2.json")
          .arg(QString::fromStdString(request.origin), QString::fromStdString(request.target));
  const QString path =
      askSavePath(tr("Export synthesis report"), "synthesis", name, tr("Report (*.json)"));
  if (path.isEmpty()) return;
  run(tr("Export failed"), path, [&] {
    controller_->exportSynthesisReport(path);
    lastReportPath_ = path;
  });
}

void ExportActions::exportOutputsDialog() {
  const QString start = settings_.value("dirs/outputs", QDir::homePath()).toString();
  const QString dir =
      QFileDialog::getExistingDirectory(status_.window(), tr("Export analysis outputs"), start);
  if (dir.isEmpty()) return;
  settings_.setValue("dirs/outputs", dir);
  run(tr("Export failed"),
      dir + QStringLiteral("/{lookup.json,steps.csv,graphs.csv,gait.csv,report.md,clips.bin}"),
      [&] { controller_->exportAnalysisOutputs(dir); });
}

}  // namespace stepgraph::studio
