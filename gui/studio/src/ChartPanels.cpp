#include "ChartPanels.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QStackedWidget>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "VtkHost.h"

namespace stepgraph::studio {

ChartPanel::ChartPanel(std::unique_ptr<views::ChartView> view, const QString& placeholder,
                       QWidget* parent)
    : QWidget(parent), chart_(std::move(view)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  toolbar_ = new QWidget(this);
  auto* bar = new QHBoxLayout(toolbar_);
  bar->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(toolbar_);
  stack_ = new QStackedWidget(this);
  placeholder_ = new QLabel(placeholder, stack_);
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  placeholder_->setMargin(8);
  placeholder_->setObjectName("placeholder");
  defaultPlaceholder_ = placeholder;
  host_ = new VtkHost(*chart_, stack_);
  stack_->addWidget(placeholder_);
  stack_->addWidget(host_);
  layout->addWidget(stack_, 1);
  baseTheme_ = chart_->theme();
}

double ChartPanel::textScaleFor(QSize sizePx) {
  // The chart's size in a 1280x800 window (the size its 9 px labels were laid out for).
  constexpr double kReferenceWidthPx = 620.0, kReferenceHeightPx = 300.0;
  constexpr double kMaxScale = 1.6;
  const double grow = std::min(sizePx.width() / kReferenceWidthPx,  //
                               sizePx.height() / kReferenceHeightPx);
  return std::clamp(std::floor(grow * 20.0) / 20.0, 1.0, kMaxScale);
}

void ChartPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  const double scale = textScaleFor(stack_->size());
  if (scale == textScale_) return;
  textScale_ = scale;
  chart_->setTheme(baseTheme_.scaled(scale));
  textScaleChanged();
  refresh();
}

// The host widget detaches the view in its destructor: delete it before the view.
ChartPanel::~ChartPanel() {
  delete host_;
}

void ChartPanel::showChart(bool show) {
  hasGraph_ = show;
  stack_->setCurrentIndex(show ? 1 : 0);
  toolbar_->setEnabled(show);
}

void ChartPanel::setPlaceholder(const QString& text) {
  placeholder_->setText(text);
}

QString ChartPanel::placeholder() const {
  return placeholder_->text();
}

void ChartPanel::refresh() {
  if (hasGraph_) host_->refresh();
}

// ---------------------------------------------------------------------------------------------

StepBarsPanel::StepBarsPanel(QWidget* parent)
    : TransitionChartPanel(
          std::make_unique<views::StepBarsView>(),
          tr("Select a transition or a take in the session browser to see its steps."), parent) {
  auto* bar = static_cast<QHBoxLayout*>(toolbar()->layout());
  bar->addWidget(new QLabel(tr("Panels:"), toolbar()));
  panelsBox_ = new QComboBox(toolbar());
  panelsBox_->setObjectName("panelsBox");
  panelsBox_->addItem(tr("Before alignment"), static_cast<int>(views::StepPanels::Before));
  panelsBox_->addItem(tr("After alignment"), static_cast<int>(views::StepPanels::After));
  panelsBox_->addItem(tr("Both"), static_cast<int>(views::StepPanels::Both));
  panelsBox_->setCurrentIndex(2);
  bar->addWidget(panelsBox_);
  colourBox_ = new QCheckBox(tr("Colour by velocity"), toolbar());
  colourBox_->setChecked(true);
  bar->addWidget(colourBox_);
  bar->addStretch(1);
  connect(panelsBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    setPanels(static_cast<views::StepPanels>(panelsBox_->itemData(index).toInt()));
  });
  connect(colourBox_, &QCheckBox::toggled, this, [this](bool on) {
    views::StepBarsOptions options = view_->options();
    options.colourBySpeed = on;
    view_->setOptions(options);
    refresh();
  });
  host()->installEventFilter(this);
  host()->setMouseTracking(true);
  showChart(false);
}

StepBarsPanel::~StepBarsPanel() = default;

void StepBarsPanel::graphChanging(const TransitionGraph* /*graph*/) {
  views::StepBarsOptions options = view_->options();
  if (!options.unaligned) return;
  options.unaligned = false;
  options.title.clear();
  view_->setOptions(options);
  panelsBox_->setEnabled(true);
  fitLegend();
}

void StepBarsPanel::showTakeSteps(const TransitionGraph& steps) {
  views::StepBarsOptions options = view_->options();
  options.unaligned = true;
  options.title = tr("Steps per take (no transition graph)").toStdString();
  view_->setOptions(options);
  // One panel only: before or after alignment mean nothing without a transition.
  panelsBox_->setEnabled(false);
  view_->setGraph(steps);
  fitLegend();
  showChart(true);
  refresh();
}

void StepBarsPanel::setPanels(views::StepPanels panels) {
  views::StepBarsOptions options = view_->options();
  options.panels = panels;
  view_->setOptions(options);
  fitLegend();
  const int index = panelsBox_->findData(static_cast<int>(panels));
  if (index >= 0 && index != panelsBox_->currentIndex()) panelsBox_->setCurrentIndex(index);
  refresh();
}

namespace {

/// Context scenes use pixels with the origin at the bottom left.
std::pair<float, float> scenePosition(const QWidget* host, const QPoint& widgetPos) {
  const double ratio = host->devicePixelRatioF();
  return {static_cast<float>(widgetPos.x() * ratio),
          static_cast<float>((host->height() - 1 - widgetPos.y()) * ratio)};
}

}  // namespace

std::optional<views::StepPick> StepBarsPanel::pickAt(const QPoint& widgetPos) const {
  const auto [x, y] = scenePosition(host(), widgetPos);
  return view_->pickAtScene(x, y);
}

QString StepBarsPanel::rowToolTipAt(const QPoint& widgetPos) const {
  const auto [x, y] = scenePosition(host(), widgetPos);
  const std::optional<int> take = view_->takeAtScene(x, y);
  if (!take) return {};
  const TakeAlignment& a = view_->graph().takes[static_cast<size_t>(*take)];
  const int row = view_->rowOfTake(*take);
  const auto& rows = view_->rows();
  const bool withMirror = row >= 0 && rows[static_cast<size_t>(row)].members.size() > 1;
  return tr("%1\nparticipant %2%3")
      .arg(QString::fromStdString(a.take.name()), QString::fromStdString(a.participant),
           withMirror ? tr("\nits mirrored copy folded in") : QString());
}

void StepBarsPanel::fitLegend() {
  // The view draws its legend swatches and its velocity scale on one row, and they collide in
  // a figure narrower than about 1000 px (both panels) or 620 px (one). On a narrow dock the
  // swatches give way: the colour scale is what reads the velocities.
  const int needPx = static_cast<int>(
      (view_->options().panels == views::StepPanels::Both ? 1000 : 620) * textScale());
  const bool fits = host()->width() >= needPx;
  if (view_->options().showLegend == fits) return;
  views::StepBarsOptions options = view_->options();
  options.showLegend = fits;
  view_->setOptions(options);
}

bool StepBarsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == host() && event->type() == QEvent::Resize) {
    fitLegend();
    return TransitionChartPanel::eventFilter(watched, event);
  }
  if (watched == host() && hasGraph()) {
    switch (event->type()) {
      case QEvent::MouseButtonPress: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() == Qt::LeftButton) {
          pressed_ = true;
          pressPos_ = mouse->pos();
        }
        break;
      }
      case QEvent::MouseButtonRelease: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        // A click, not the end of a pan: the chart pans on drag.
        if (pressed_ && mouse->button() == Qt::LeftButton &&
            (mouse->pos() - pressPos_).manhattanLength() <= 4) {
          if (const auto pick = pickAt(mouse->pos())) emit stepClicked(pick->take, pick->stepIndex);
        }
        pressed_ = false;
        break;
      }
      case QEvent::MouseMove: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->buttons() != Qt::NoButton) break;
        if (const auto pick = pickAt(mouse->pos())) {
          const QString text =
              tr("%1\nstep %2 (aligned %3%4)\n%5 m/s, %6 s%7%8")
                  .arg(QString::fromStdString(pick->take.name()))
                  .arg(pick->stepIndex)
                  .arg(pick->alignedIndex > 0 ? "+" : "")
                  .arg(pick->alignedIndex)
                  .arg(pick->speedMps, 0, 'f', 2)
                  .arg(pick->durationS, 0, 'f', 3)
                  .arg(pick->isKey ? tr("\nkey step") : (pick->kept ? QString() : tr("\ndropped")))
                  .arg(pick->edited ? tr("\nedited (annotations)") : QString());
          QToolTip::showText(mouse->globalPos(), text, host());
        } else if (const QString row = rowToolTipAt(mouse->pos()); !row.isEmpty()) {
          // Over a row label (or between a row's steps): the take's full path.
          QToolTip::showText(mouse->globalPos(), row, host());
        } else {
          QToolTip::hideText();
        }
        break;
      }
      default:
        break;
    }
  }
  return TransitionChartPanel::eventFilter(watched, event);
}

// ---------------------------------------------------------------------------------------------

VelocityBandPanel::VelocityBandPanel(QWidget* parent)
    : TransitionChartPanel(std::make_unique<views::VelocityBandView>(),
                           tr("Select a transition to see its velocity band."), parent) {
  auto* bar = static_cast<QHBoxLayout*>(toolbar()->layout());
  auto addBox = [this, bar](const QString& text, const char* name) {
    auto* box = new QCheckBox(text, toolbar());
    box->setObjectName(name);
    box->setChecked(true);
    bar->addWidget(box);
    connect(box, &QCheckBox::toggled, this, &VelocityBandPanel::applyOptions);
    return box;
  };
  minMax_ = addBox(tr("Min/max"), "showMinMax");
  std_ = addBox(tr("\u00b11 std"), "showStd");
  takes_ = addBox(tr("Takes"), "showTakes");
  synthesis_ = addBox(tr("Synthesis"), "showSynthesis");
  linear_ = addBox(tr("Linear"), "showLinear");
  linear_->setToolTip(
      tr("The linear baseline: a straight velocity ramp between the synthesis' "
         "two velocities"));
  bar->addStretch(1);
  showChart(false);
}

VelocityBandPanel::~VelocityBandPanel() = default;

void VelocityBandPanel::applyOptions() {
  views::VelocityBandOptions options = view_->options();
  options.showMinMax = minMax_->isChecked();
  options.showStd = std_->isChecked();
  options.showTakes = takes_->isChecked();
  options.showSynthesis = synthesis_->isChecked();
  options.showRequested = synthesis_->isChecked();
  options.showLinear = linear_->isChecked();
  view_->setOptions(options);
  refresh();
}

void VelocityBandPanel::setOverlay(std::optional<views::SynthesisOverlay> overlay) {
  view_->setOverlay(std::move(overlay));
  refresh();
}

}  // namespace stepgraph::studio
