#include "stepgraph/views/TransitionChartView.h"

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

}  // namespace stepgraph::views
