#include "stepgraph/views/TransitionChartView.h"

#include "Canvas.h"

namespace stepgraph::views {

const char* mirrorModeName(MirrorMode mode) {
  switch (mode) {
    case MirrorMode::Show:
      return "show";
    case MirrorMode::Hide:
      return "hide";
    case MirrorMode::Merge:
      return "merge";
  }
  return "merge";
}

std::optional<MirrorMode> mirrorModeFromName(std::string_view name) {
  for (MirrorMode mode : {MirrorMode::Show, MirrorMode::Hide, MirrorMode::Merge}) {
    if (name == mirrorModeName(mode)) return mode;
  }
  return std::nullopt;
}

void TransitionChartView::setGraph(const TransitionGraph& graph) {
  graph_ = graph;
  if (highlighted_ >= static_cast<int>(graph_.takes.size())) highlighted_ = -1;
  graphChanged();
  markDirty();
}

void TransitionChartView::setHighlightedTake(int takeIndex) {
  if (takeIndex < -1 || takeIndex >= static_cast<int>(graph_.takes.size())) return;
  highlighted_ = takeIndex;
  markDirty();
}

bool TransitionChartView::setHighlightedTake(const TakeRef& take) {
  const int index = findTake(graph_, take);
  setHighlightedTake(index);
  return index >= 0;
}

std::optional<TakeRef> TransitionChartView::highlightedTakeRef() const {
  if (highlighted_ < 0) return std::nullopt;
  return graph_.takes[static_cast<size_t>(highlighted_)].take;
}

void TransitionChartView::setLook(const FigureLook& look) {
  look_ = look;
  graphChanged();  // row labels come from the look
  markDirty();
}

std::string TransitionChartView::mappedLabel(const TakeRef& take) const {
  if (look_.takeLabels.empty()) return {};
  const auto find = [this](const std::string& key) -> const std::string* {
    const auto it = look_.takeLabels.find(key);
    return it == look_.takeLabels.end() ? nullptr : &it->second;
  };
  if (const std::string* exact = find(take.name())) return *exact;
  // The capture's keys: its path, file name and stem; a mirror takes them with " (mirror)".
  const std::string& id = take.id;
  const std::string file = id.substr(id.find_last_of('/') + 1);
  const auto dot = file.find_last_of('.');
  const std::string stem = dot == std::string::npos || dot == 0 ? file : file.substr(0, dot);
  for (const std::string& key : {id, file, stem}) {
    if (const std::string* label = find(key)) {
      return take.mirrored ? *label + " (mirror)" : *label;
    }
  }
  return {};
}

LegendPlacement TransitionChartView::legendPlacement(double widthPt) const {
  if (look_.legend != LegendPlacement::Auto) return look_.legend;
  return widthPt >= 5.0 * 72.0 ? LegendPlacement::Right : LegendPlacement::Below;
}

double TransitionChartView::drawPanelLetter(figure::Canvas& canvas, double x, double y) const {
  if (look_.panelLetter.empty()) return x;
  const Theme::ChartSizes s = theme().chartSizes();
  const double sizePt = s.titlePt * 1.2;
  const FigureBox box = canvas.text(
      look_.panelLetter, x, y,
      {sizePt, true, theme().text, figure::HAlign::Left, figure::VAlign::Top}, "panel-letter");
  return x + box.widthPt + 0.5 * sizePt;
}

}  // namespace stepgraph::views
