#include "stepgraph/views/StepBarsView.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "Canvas.h"
#include "FigureLayout.h"
#include "stepgraph/analytics/Text.h"

namespace stepgraph::views {

using figure::Canvas;
using figure::HAlign;
using figure::Stroke;
using figure::TextStyle;
using figure::VAlign;

namespace {

constexpr double kHalfWidth = 0.42;   // of a step rectangle, in step columns
constexpr double kHalfHeight = 0.36;  // of a step rectangle, in rows
// The mark of an edited step: a tab in its top-left corner, about a quarter of the step wide
// and half its height, so that the speed colour still shows around it.
constexpr double kEditedMarkWidth = 0.26;   // of the step's width
constexpr double kEditedMarkHeight = 0.48;  // of the step's height
/// A row is this many tick-label heights tall in a figure of preferred height.
constexpr double kRowPitchLines = 1.45;

bool isKeyStep(const TakeAlignment& take, const AlignedStep& step) {
  return step.stepIndex == take.keyStepIndex;
}

double luminance(const Rgb& c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

/// The edited-step tab on a step's rectangle (x, y: its top-left corner, points): dark, with a
/// thin light edge so that it stands out on the dark end of the speed scale too.
void drawEditedMark(Canvas& c, double x, double y, double w, double h, const Theme& t,
                    double outlinePt) {
  c.rect(x, y, kEditedMarkWidth * w, kEditedMarkHeight * h, t.text,
         Stroke{t.background, outlinePt});
}

double lineHeight(double sizePt) {
  return figure::measureText("Mg", sizePt).heightPt();
}

/// The participant as a row names it: the manifest's subject up to any note in brackets
/// ("bandai-actor(unspecified)" -> "bandai-actor"); empty when the manifest has none.
std::string participantTag(const std::string& participant) {
  const std::string head = participant.substr(0, participant.find('('));
  const std::string tag(trimmed(head));
  return tag == "-" ? std::string() : tag;
}

/// A take's row label: the participant and the take's name, short enough to read at a glance
/// ("cmu16 · 16_08", "accad-female1 · C02_RunToStand"). The folders and the extension repeat on
/// every row, and a name that repeats the participant ("Female1_...") says it once; the full
/// path is in the studio's tooltip.
/// "cmu16" before "cmu127": digit runs compare as numbers, the rest as text.
bool naturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie])) ++ie;
      while (je < b.size() && digit(b[je])) ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const auto trim = [](const std::string& n) {
        return n.substr(std::min(n.find_first_not_of('0'), n.size()));
      };
      const std::string ta = trim(na), tb = trim(nb);
      if (ta.size() != tb.size()) return ta.size() < tb.size();
      if (ta != tb) return ta < tb;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

std::string rowLabel(const TakeAlignment& take, bool asMirror) {
  const std::string& id = take.take.id;
  std::string stem = id.substr(id.find_last_of('/') + 1);
  if (const auto dot = stem.find_last_of('.'); dot != std::string::npos && dot > 0) {
    stem = stem.substr(0, dot);
  }
  const std::string tag = participantTag(take.participant);
  // "accad-female1" and "Female1_C02_RunToStand": drop the repeated "Female1_".
  const std::string lowerStem = toLower(stem);
  const std::string lowerTag = toLower(tag);
  for (size_t from = 0; from < lowerTag.size(); ++from) {
    const std::string tail = lowerTag.substr(from);
    if (tail.size() >= 3 && startsWith(lowerStem, tail + "_") &&
        (from == 0 || !std::isalnum(static_cast<unsigned char>(lowerTag[from - 1])))) {
      stem = stem.substr(tail.size() + 1);
      break;
    }
  }
  std::string label = tag.empty() ? stem : tag + " \xc2\xb7 " + stem;
  if (asMirror) label += " (mirror)";
  return label;
}

/// The first of `candidates` that fits `maxWidthPt`, shortened with an ellipsis if none does.
std::string firstFitting(const std::vector<std::string>& candidates, double maxWidthPt,
                         double sizePt, bool bold) {
  for (const std::string& c : candidates)
    if (figure::measureText(c, sizePt, bold).widthPt <= maxWidthPt) return c;
  return figure::ellipsize(candidates.back(), maxWidthPt, sizePt, bold);
}

/// Keeps the head and the tail of a long name (take names differ at their ends).
std::string shortenMiddle(const std::string& text, double maxWidthPt, double sizePt) {
  if (figure::measureText(text, sizePt).widthPt <= maxWidthPt) return text;
  const std::string dots = "\xe2\x80\xa6";
  // Cut at character boundaries: half a UTF-8 sequence is not text.
  const auto continuation = [&](size_t i) {
    return i < text.size() && (static_cast<unsigned char>(text[i]) & 0xc0) == 0x80;
  };
  for (size_t keep = text.size(); keep-- > 2;) {
    size_t head = keep / 2, tailStart = text.size() - (keep - head);
    while (head > 0 && continuation(head)) --head;
    while (continuation(tailStart)) ++tailStart;
    const std::string s = text.substr(0, head) + dots + text.substr(tailStart);
    if (figure::measureText(s, sizePt).widthPt <= maxWidthPt) return s;
  }
  return dots;
}

/// Row labels that fit `maxWidthPt` and stay apart: a long label first says "(m)" for
/// "(mirror)", then loses its participant (the rows are grouped by participant, with a line
/// between groups) unless another row then reads the same, in which case the participant is
/// shortened instead; the take's name is shortened in the middle last. Labels that still read
/// alike get a number, so no two rows carry one label.
/// The label of a mirror's row right under its capture's: the row above names the take.
const std::string kMirrorRow = "\xe2\x80\x83(mirror)";  // an em space, then "(mirror)"

std::vector<std::string> fitRowLabels(const std::vector<std::string>& full, double maxWidthPt,
                                      double sizePt) {
  static const std::string kMirror = " (mirror)", kShortMirror = " (m)", kDot = " \xc2\xb7 ";
  const auto widthOf = [&](const std::string& t) { return figure::measureText(t, sizePt).widthPt; };
  const auto fits = [&](const std::string& t) { return widthOf(t) <= maxWidthPt; };
  struct Parts {
    std::string tag, stem, suffix;
  };
  std::vector<Parts> parts;
  for (const std::string& label : full) {
    Parts p;
    std::string base = label;
    if (base.size() > kMirror.size() &&
        base.compare(base.size() - kMirror.size(), kMirror.size(), kMirror) == 0) {
      base.resize(base.size() - kMirror.size());
      p.suffix = kShortMirror;
    }
    if (const auto dot = base.find(kDot); dot != std::string::npos) {
      p.tag = base.substr(0, dot);
      base = base.substr(dot + kDot.size());
    }
    p.stem = base;
    parts.push_back(p);
  }
  // Stems (with their mirror mark) that more than one row has: those keep a participant.
  std::map<std::string, int> stems;
  for (const Parts& p : parts) stems[p.stem + p.suffix] += 1;
  std::vector<std::string> out;
  for (size_t i = 0; i < full.size(); ++i) {
    const Parts& p = parts[i];
    if (fits(full[i]) || full[i] == kMirrorRow) {
      out.push_back(full[i]);
      continue;
    }
    const std::string withTag =
        p.tag.empty() ? p.stem + p.suffix : p.tag + kDot + p.stem + p.suffix;
    if (fits(withTag)) {
      out.push_back(withTag);
      continue;
    }
    const bool shared = stems[p.stem + p.suffix] > 1 && !p.tag.empty();
    if (!shared && fits(p.stem + p.suffix)) {
      out.push_back(p.stem + p.suffix);
      continue;
    }
    if (shared) {
      // Both halves shortened: the participant tells the rows apart, the take names the row.
      const double room = maxWidthPt - widthOf(kDot + p.suffix);
      // Participants differ at their ends as often as at their starts ("accad-female1",
      // "accad-male1"): keep the head, where the two differ first.
      const std::string tag =
          figure::ellipsize(p.tag, std::min(widthOf(p.tag), 0.7 * room), sizePt, false);
      out.push_back(tag + kDot + shortenMiddle(p.stem, room - widthOf(tag), sizePt) + p.suffix);
      continue;
    }
    out.push_back(shortenMiddle(p.stem, std::max(0.0, maxWidthPt - widthOf(p.suffix)), sizePt) +
                  p.suffix);
  }
  std::map<std::string, int> seen;
  for (const std::string& l : out) seen[l] += 1;
  std::map<std::string, int> numbered;
  for (std::string& l : out) {
    if (seen[l] < 2 || l == kMirrorRow) continue;
    const int n = ++numbered[l];
    l += " #" + std::to_string(n);
  }
  return out;
}

}  // namespace

StepBarsView::StepBarsView() {
  before_.which = StepPanel::Before;
  after_.which = StepPanel::After;
}

StepBarsView::~StepBarsView() = default;

void StepBarsView::graphChanged() {
  rowsValid_ = false;
  highlightedStep_ = -1;
  before_.laidOut = after_.laidOut = false;
}

void StepBarsView::setHighlightedStep(int stepIndex) {
  highlightedStep_ = stepIndex < 0 ? -1 : stepIndex;
  markDirty();
}

void StepBarsView::setOptions(const StepBarsOptions& options) {
  options_ = options;
  rowsValid_ = false;
  markDirty();
}

void StepBarsView::buildRows() const {
  if (rowsValid_) return;
  rows_.clear();
  // The look's label map first; a capture's mirror row named as the capture, plus "(mirror)".
  const auto labelOf = [this](const TakeAlignment& take, bool asMirror) {
    TakeRef ref = take.take;
    ref.mirrored = asMirror;
    const std::string mapped = mappedLabel(ref);
    return mapped.empty() ? rowLabel(take, asMirror) : mapped;
  };
  std::map<std::string, size_t> rowOfCapture;
  for (size_t i = 0; i < graph_.takes.size(); ++i) {
    const TakeAlignment& take = graph_.takes[i];
    const int index = static_cast<int>(i);
    if (options_.mirrors == MirrorMode::Show) {
      rows_.push_back({index, {index}, labelOf(take, take.take.mirrored)});
      continue;
    }
    const std::string capture = take.take.id;
    const auto found = rowOfCapture.find(capture);
    if (found == rowOfCapture.end()) {
      rowOfCapture[capture] = rows_.size();
      rows_.push_back({index, {index}, labelOf(take, take.take.mirrored)});
      continue;
    }
    Row& row = rows_[found->second];
    row.members.push_back(index);
    // The captured (unmirrored) clip is the one a row draws.
    if (graph_.takes[static_cast<size_t>(row.take)].take.mirrored && !take.take.mirrored) {
      row.take = index;
      row.label = labelOf(take, false);
    }
  }
  if (options_.mirrors == MirrorMode::Hide) {
    // A capture's mirror goes; a mirror whose capture is absent stays (it is all there is).
    for (Row& row : rows_) row.members = {row.take};
  }
  // Rows group by participant (a separator line between groups), then read in name order.
  const auto participantOf = [this](const Row& row) {
    return participantTag(graph_.takes[static_cast<size_t>(row.take)].participant);
  };
  std::stable_sort(rows_.begin(), rows_.end(), [&](const Row& a, const Row& b) {
    const std::string pa = participantOf(a), pb = participantOf(b);
    return pa != pb ? naturalLess(pa, pb) : naturalLess(a.label, b.label);
  });
  rowsValid_ = true;
}

std::optional<int> StepBarsView::takeAtScene(float xPx, float yPx) const {
  // The leftmost panel's rows, from its label column to the right edge of the figure.
  const Panel& p = shown(StepPanel::Before) ? before_ : after_;
  if (!p.laidOut) return std::nullopt;
  double xPt = 0, yPt = 0;
  if (!sceneToPoints(xPx, yPx, xPt, yPt)) return std::nullopt;
  if (yPt < p.yPt || yPt > p.yPt + p.hPt) return std::nullopt;
  const figure::Frame f{p.xPt, p.yPt, p.wPt, p.hPt, p.xMin, p.xMax, p.yMin, p.yMax};
  const auto& rowList = rows();
  const int rowCount = static_cast<int>(rowList.size());
  const int row = static_cast<int>(std::lround(rowCount - 1.0 - f.dataY(yPt)));
  if (row < 0 || row >= rowCount) return std::nullopt;
  return rowList[static_cast<size_t>(row)].take;
}

const std::vector<StepBarsView::Row>& StepBarsView::rows() const {
  buildRows();
  return rows_;
}

int StepBarsView::rowOfTake(int takeIndex) const {
  const auto& r = rows();
  for (size_t i = 0; i < r.size(); ++i) {
    if (std::find(r[i].members.begin(), r[i].members.end(), takeIndex) != r[i].members.end())
      return static_cast<int>(i);
  }
  return -1;
}

bool StepBarsView::shown(StepPanel which) const {
  if (graph_.takes.empty()) return false;
  if (options_.unaligned) return which == StepPanel::Before;
  return options_.panels == StepPanels::Both ||
         (options_.panels == StepPanels::Before) == (which == StepPanel::Before);
}

double StepBarsView::rowY(int takeIndex) const {
  const int row = rowOfTake(takeIndex);
  if (row < 0) return -1.0;
  return static_cast<double>(rows().size()) - 1.0 - row;
}

bool StepBarsView::anyEdited() const {
  for (const Row& row : rows()) {
    for (const AlignedStep& step : graph_.takes[static_cast<size_t>(row.take)].steps) {
      if (step.edited) return true;
    }
  }
  return false;
}

SpeedRange StepBarsView::speedRange() const {
  if (options_.speedRange) return *options_.speedRange;
  SpeedRange range;
  if (options_.niceRange) {
    double lo = std::numeric_limits<double>::max(), hi = 0.0;
    for (const TakeAlignment& take : graph_.takes)
      for (const AlignedStep& step : take.steps)
        if (std::isfinite(step.speedMps))
          lo = std::min(lo, step.speedMps), hi = std::max(hi, step.speedMps);
    if (lo <= hi) {
      const auto [a, b] = figure::niceSpeedRange(std::max(0.0, lo), hi);
      range.minMps = a;
      range.maxMps = b;
      return range;
    }
  }
  for (const TakeAlignment& take : graph_.takes) {
    for (const AlignedStep& step : take.steps) {
      // A step faster than the fixed scale widens it to the next whole m/s, rather than
      // clamp it onto the scale's end and misreport it.
      if (step.speedMps > range.maxMps) range.maxMps = std::ceil(step.speedMps);
    }
  }
  return range;
}

std::pair<int, int> StepBarsView::preferredSize(int takeCount, StepPanels panels) {
  const int width = panels == StepPanels::Both ? 1200 : 760;
  const int height = std::clamp(150 + 26 * std::max(1, takeCount), 360, 4000);
  return {width, height};
}

double StepBarsView::preferredHeightIn(double widthIn, double fontScale) const {
  // Measure the header and axes with the type the figure will be drawn with.
  Theme t = theme();
  t.scale *= fontScale;
  const figure::FontScope font(t.chartFont);
  const double widthPt = widthIn * 72.0;
  const Theme::ChartSizes s = t.chartSizes();
  double header = headerHeightPt(nullptr, widthPt, t);
  if (barsLegend() == LegendPlacement::Below) {
    const double h = figure::layoutLegend(nullptr, legendItems(t), 0, 0, widthPt - 2 * s.padPt, t);
    if (h > 0) header += h + 0.8 * s.padPt;
  }
  const double footer = s.tickLengthPt + s.tickGapPt * 2.2 + lineHeight(s.tickPt) +
                        lineHeight(s.axisTitlePt) + s.padPt;
  const int rowCount = std::max<int>(1, static_cast<int>(rows().size()));
  const double rowsPt = rowCount * kRowPitchLines * lineHeight(s.tickPt);
  return std::max(2.0, (header + rowsPt + footer) / 72.0);
}

double StepBarsView::headerHeightPt(Canvas* canvas, double widthPt, const Theme& t) const {
  const Theme::ChartSizes s = t.chartSizes();
  const double pad = s.padPt;
  const double inner = widthPt - 2 * pad;
  double y = pad;
  const int rowCount = static_cast<int>(rows().size());
  const double letterPt = s.titlePt * 1.2;
  const double titleX =
      canvas ? drawPanelLetter(*canvas, pad, y)
             : pad + (look_.panelLetter.empty()
                          ? 0.0
                          : figure::measureText(look_.panelLetter, letterPt, true).widthPt +
                                0.5 * letterPt);
  const double textW = widthPt - pad - titleX;
  const double yText = y;
  if (look_.showTitle) {
    std::string title = !look_.title.empty() ? look_.title : options_.title;
    if (title.empty()) {
      title = graph_.origin + " > " + graph_.target + ": steps per " +
              (options_.mirrors == MirrorMode::Show ? "clip" : "capture");
    }
    const auto titleLines = figure::wrapText(title, textW, s.titlePt, true, 2);
    const TextStyle titleStyle{s.titlePt, true, t.text, HAlign::Left, VAlign::Top};
    if (canvas) {
      figure::drawLines(*canvas, titleLines, titleX, y, titleStyle, "title");
    }
    y += titleLines.size() * lineHeight(s.titlePt) * 1.05;
  }
  if (graph_.takes.empty())
    return std::max(y, look_.panelLetter.empty() ? y : y + lineHeight(letterPt));

  // Who the rows are: captures, and what happened to their mirrored copies.
  int captures = 0, mirrors = 0;
  {
    std::map<std::string, int> seen;
    for (const TakeAlignment& take : graph_.takes) {
      seen[take.take.id] += 1;
      mirrors += take.take.mirrored ? 1 : 0;
    }
    captures = static_cast<int>(seen.size());
  }
  std::string sub = std::to_string(captures) + (captures == 1 ? " capture" : " captures");
  if (mirrors > 0) {
    sub += options_.mirrors == MirrorMode::Merge ? " (mirrored copies folded in)"
           : options_.mirrors == MirrorMode::Hide
               ? " (mirrored copies hidden)"
               : ", " + std::to_string(rowCount) + " rows with the mirrored copies";
  }
  sub += options_.unaligned
             ? std::string("; the detected steps in take order, not aligned")
             : std::string("; key step: ") +
                   (graph_.extreme == KeyExtreme::Max ? "maximum" : "minimum") + " root velocity";
  if (!look_.subtitle.empty()) sub = look_.subtitle;
  if (look_.showSubtitle) {
    const auto subLines = figure::wrapText(sub, textW, s.subtitlePt, false, 2);
    const TextStyle subStyle{s.subtitlePt, false, t.text.mix(t.background, 0.25), HAlign::Left,
                             VAlign::Top};
    if (look_.showTitle) y += 0.15 * s.subtitlePt;
    if (canvas) figure::drawLines(*canvas, subLines, titleX, y, subStyle, "subtitle");
    y += subLines.size() * lineHeight(s.subtitlePt) * 1.05;
  }
  if (!look_.panelLetter.empty()) y = std::max(y, yText + lineHeight(letterPt));
  if (y > yText) y += 0.5 * pad;

  // Legend: only what the panels draw.
  if (barsLegend() == LegendPlacement::Above) {
    const double legendH = figure::layoutLegend(canvas, legendItems(t), pad, y, inner, t);
    if (legendH > 0) y += legendH + 0.8 * pad;
  }
  // Panel titles.
  y += lineHeight(s.axisTitlePt) + 0.4 * pad;
  return y;
}

LegendPlacement StepBarsView::barsLegend() const {
  switch (look_.legend) {
    case LegendPlacement::Off:
      return LegendPlacement::Off;
    case LegendPlacement::Below:
    case LegendPlacement::Right:
    case LegendPlacement::Inside:
      return LegendPlacement::Below;
    default:
      return LegendPlacement::Above;
  }
}

std::vector<figure::LegendItem> StepBarsView::legendItems(const Theme& t) const {
  std::vector<figure::LegendItem> items;
  if (graph_.takes.empty() || barsLegend() == LegendPlacement::Off) return items;
  const Theme::ChartSizes s = t.chartSizes();
  const SpeedRange range = speedRange();
  // The swatches in the colours the steps they stand for have: the median speed of the kept
  // and of the dropped steps (dropped steps are the slow ends of a take, so a fixed sample
  // colour showed them in a hue no dropped step has).
  std::vector<double> keptSpeeds, droppedSpeeds;
  for (const Row& row : rows()) {
    for (const AlignedStep& st : graph_.takes[static_cast<size_t>(row.take)].steps) {
      if (std::isfinite(st.speedMps)) (st.kept ? keptSpeeds : droppedSpeeds).push_back(st.speedMps);
    }
  }
  const auto colourOf = [&](std::vector<double> speeds) {
    if (!options_.colourBySpeed) return t.mean.mix(t.background, 0.35);
    if (speeds.empty()) return Theme::velocityColour(0.62);
    std::nth_element(speeds.begin(), speeds.begin() + speeds.size() / 2, speeds.end());
    return figure::speedColour(speeds[speeds.size() / 2], range.minMps, range.maxMps);
  };
  const Rgb sample = colourOf(keptSpeeds);
  const Rgb droppedSample = colourOf(droppedSpeeds);
  const Theme::ChartSizes sz = s;
  if (options_.showLegend) {
    if (!options_.unaligned)
      items.push_back(
          {"key step", 0, [t, sz, sample](Canvas& c, double x, double yy, double w, double h) {
             c.rect(x, yy, w, h, sample);
             c.hatch(x, yy, w, h, sz.hatchSpacingPt, {Rgb{0, 0, 0}, sz.hatchLinePt});
             const double b = sz.keyBorderPt;
             c.rect(x + b / 2, yy + b / 2, w - b, h - b, std::nullopt, Stroke{Rgb{0, 0, 0}, b});
           }});
    items.push_back(
        {"kept step", 0, [t, sz, sample](Canvas& c, double x, double yy, double w, double h) {
           c.rect(x, yy, w, h, sample, Stroke{t.axis.mix(t.background, 0.5), sz.stepOutlinePt});
         }});
    bool anyDropped = false, anyRest = false;
    for (const Row& row : rows()) {
      for (const AlignedStep& st : graph_.takes[static_cast<size_t>(row.take)].steps) {
        anyDropped |= !st.kept;
        anyRest |= (st.fromRest || st.toRest) &&
                   !isKeyStep(graph_.takes[static_cast<size_t>(row.take)], st);
      }
    }
    if (anyDropped) {
      const Rgb faded = droppedSample.mix(t.background, t.droppedFade);
      items.push_back(
          {"dropped step", 0, [t, sz, faded](Canvas& c, double x, double yy, double w, double h) {
             c.rect(x, yy, w, h, faded, Stroke{t.axis.mix(t.background, 0.55), sz.stepOutlinePt});
           }});
    }
    if (anyRest && options_.showRestSteps) {
      const Rgb light = sample.mix(t.background, 0.5);
      items.push_back({"step from/to standing", 0,
                       [t, sz, light](Canvas& c, double x, double yy, double w, double h) {
                         c.rect(x, yy, w, h, light);
                         const double b = sz.stepOutlinePt * 2;
                         c.rect(x + b / 2, yy + b / 2, w - b, h - b, std::nullopt,
                                Stroke{t.axis, b, figure::Dash::Dashed});
                       }});
    }
    if (anyEdited()) {
      items.push_back(
          {"edited step (annotations)", 0,
           [t, sz, sample](Canvas& c, double x, double yy, double w, double h) {
             c.rect(x, yy, w, h, sample, Stroke{t.axis.mix(t.background, 0.5), sz.stepOutlinePt});
             drawEditedMark(c, x, yy, w, h, t, sz.stepOutlinePt);
           }});
    }
    if (options_.showWindow && shown(StepPanel::After)) {
      items.push_back(
          {"kept window (" + std::to_string(graph_.stepsBefore) + " before, " +
               std::to_string(graph_.stepsAfter) + " after)",
           0, [t, sz](Canvas& c, double x, double yy, double w, double h) {
             c.rect(x, yy, w, h, t.window, Stroke{t.window.mix(t.axis, 0.3), sz.stepOutlinePt});
           }});
    }
    if (highlighted_ >= 0) {
      const TakeRef& selected = graph_.takes[static_cast<size_t>(highlighted_)].take;
      const std::string mapped = mappedLabel(selected);
      items.push_back({"selected: " + (mapped.empty() ? selected.name() : mapped), 0,
                       [t, sz](Canvas& c, double x, double yy, double w, double h) {
                         c.rect(x, yy, w, h, t.highlight.mix(t.background, 0.8),
                                Stroke{t.highlight, sz.stepOutlinePt});
                       }});
    }
  }
  if (options_.showSpeedScale && options_.colourBySpeed) {
    items.push_back(figure::colourBarItem(range.minMps, range.maxMps, t));
  }
  return items;
}

void StepBarsView::draw(Canvas& canvas) {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  const double W = canvas.widthPt(), H = canvas.heightPt();
  const double pad = s.padPt;
  before_.laidOut = after_.laidOut = false;
  const double top = headerHeightPt(&canvas, W, t);
  const auto& rowList = rows();
  if (graph_.takes.empty()) {
    std::string note = "No takes to draw: ";
    note += graph_.derived ? "this graph is derived from " + graph_.derivedFrom +
                                 " (Table I), it has no captured takes; draw " +
                                 graph_.derivedFrom + " for its steps."
                           : "the transition has no aligned takes.";
    const auto lines = figure::wrapText(note, W - 2 * pad, s.notePt, false, 4);
    const double h = lines.size() * lineHeight(s.notePt) * 1.05;
    figure::drawLines(canvas, lines, pad, std::max(top, (H - h) / 2),
                      {s.notePt, false, t.text, HAlign::Left, VAlign::Top}, "note");
    return;
  }

  // Columns of each panel.
  for (Panel* p : {&before_, &after_}) {
    const bool aligned = p->which == StepPanel::After;
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::lowest();
    for (const Row& row : rowList) {
      for (const AlignedStep& step : graph_.takes[static_cast<size_t>(row.take)].steps) {
        const int x = aligned ? step.alignedIndex : step.stepIndex;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (lo > hi) lo = hi = 0;
    if (aligned) {  // keep the whole kept window visible even if no take reaches its edge
      lo = std::min(lo, -graph_.stepsBefore);
      hi = std::max(hi, graph_.stepsAfter);
    }
    p->lo = lo;
    p->hi = hi;
    p->xMin = lo - 0.6;
    p->xMax = hi + 0.6;
    p->yMin = -0.6;
    p->yMax = static_cast<double>(rowList.size()) - 0.4;
  }

  // Take names: as large as the rows allow, never below the minimum; when even that does not
  // fit, only every n-th row is named.
  const double bottomAxisH =
      s.tickLengthPt + s.tickGapPt * 2.2 + lineHeight(s.tickPt) + lineHeight(s.axisTitlePt);
  double legendBelowH = 0.0;
  const std::vector<figure::LegendItem> below =
      barsLegend() == LegendPlacement::Below ? legendItems(t) : std::vector<figure::LegendItem>{};
  if (!below.empty()) {
    legendBelowH = figure::layoutLegend(nullptr, below, pad, 0, W - 2 * pad, t);
    figure::layoutLegend(&canvas, below, pad, H - pad - legendBelowH, W - 2 * pad, t);
    legendBelowH += 0.8 * pad;
  }
  const double plotTop = top, plotBottom = H - pad - legendBelowH - bottomAxisH;
  const double plotH = std::max(10.0, plotBottom - plotTop);
  const int rowCount = static_cast<int>(rowList.size());
  const double pitch = plotH / (rowCount + 0.2);  // the y range is rows + 0.2 rows tall
  const double perPt = lineHeight(1.0) * 1.08;
  double labelPt = std::min(s.tickPt, pitch / perPt);
  int labelEvery = 1;
  if (labelPt < s.minTextPt) {
    labelPt = s.minTextPt;
    labelEvery = static_cast<int>(std::ceil(labelPt * perPt / pitch));
  }
  double labelW = 0.0;
  const double maxLabelW = 0.36 * W;
  std::vector<std::string> labels;
  for (size_t r = 0; r < rowList.size(); ++r) {
    // A mirror's row right under its capture's says only that: the take is named above it.
    const TakeRef& take = graph_.takes[static_cast<size_t>(rowList[r].take)].take;
    const bool underCapture =
        r > 0 && take.mirrored &&
        graph_.takes[static_cast<size_t>(rowList[r - 1].take)].take == take.counterpart();
    labels.push_back(underCapture && mappedLabel(take).empty() ? kMirrorRow : rowList[r].label);
  }
  labels = fitRowLabels(labels, maxLabelW, labelPt);
  for (const std::string& l : labels)
    labelW = std::max(labelW, figure::measureText(l, labelPt).widthPt);
  const double left = pad + labelW + s.tickLengthPt + s.tickGapPt;
  const double right = pad;
  const bool both = shown(StepPanel::Before) && shown(StepPanel::After);
  const double gap = both ? 1.6 * s.axisTitlePt : 0.0;
  const double plotW = std::max(20.0, W - left - right - gap);
  double wBefore = plotW, wAfter = plotW;
  if (both) {
    const double spanB = before_.xMax - before_.xMin, spanA = after_.xMax - after_.xMin;
    const double share = std::clamp(spanB / (spanB + spanA), 0.3, 0.7);
    wBefore = plotW * share;
    wAfter = plotW - wBefore;
  }
  double x = left;
  const TextStyle panelTitle{s.axisTitlePt, true, t.text, HAlign::Left, VAlign::Bottom};
  for (Panel* p : {&before_, &after_}) {
    if (!shown(p->which)) continue;
    p->xPt = x;
    p->yPt = plotTop;
    p->wPt = p->which == StepPanel::Before ? wBefore : wAfter;
    p->hPt = plotH;
    p->laidOut = true;
    const std::string label =
        p->which == StepPanel::Before
            ? (options_.unaligned
                   ? firstFitting({"Steps in take order", "Steps"}, p->wPt, s.axisTitlePt, true)
                   : firstFitting({"Before alignment", "Before"}, p->wPt, s.axisTitlePt, true))
            : firstFitting({"After alignment on the key step", "After alignment", "After"}, p->wPt,
                           s.axisTitlePt, true);
    canvas.text(label, p->xPt, plotTop - 0.4 * pad, panelTitle, "panel-title");
    // Rows line up across panels: only the leftmost one names them.
    const bool leftmost = p->which == StepPanel::Before || !shown(StepPanel::Before);
    drawPanel(canvas, *p, labelPt, leftmost ? labelEvery : 0);
    if (leftmost) {
      for (int r = 0; r < rowCount; r += labelEvery) {
        const double yPt =
            p->yPt + p->hPt - ((rowCount - 1.0 - r) - p->yMin) / (p->yMax - p->yMin) * p->hPt;
        const Stroke spine{t.axis, s.axisLinePt};
        canvas.line({p->xPt - s.tickLengthPt, yPt}, {p->xPt, yPt}, spine);
        canvas.text(labels[static_cast<size_t>(r)], p->xPt - s.tickLengthPt - s.tickGapPt, yPt,
                    {labelPt, false, t.text, HAlign::Right, VAlign::Middle}, "tick");
      }
    }
    x += p->wPt + gap;
  }
}

void StepBarsView::drawPanel(Canvas& canvas, Panel& p, double /*rowLabelPt*/, int /*labelEvery*/) {
  const Theme& t = theme();
  const Theme::ChartSizes s = t.chartSizes();
  const bool aligned = p.which == StepPanel::After;
  figure::Frame f{p.xPt, p.yPt, p.wPt, p.hPt, p.xMin, p.xMax, p.yMin, p.yMax};
  const auto& rowList = rows();
  const int rowCount = static_cast<int>(rowList.size());
  const auto rectOf = [&](double x0, double y0, double x1, double y1) {
    const double l = f.px(x0), r = f.px(x1), top = f.py(y1), bottom = f.py(y0);
    return std::array<double, 4>{l, top, r - l, bottom - top};
  };
  canvas.pushClip(f.x, f.y, f.w, f.h);
  if (aligned && options_.showWindow) {
    auto w = rectOf(-graph_.stepsBefore - 0.5, p.yMin, graph_.stepsAfter + 0.5, p.yMax);
    canvas.rect(w[0], w[1], w[2], w[3], t.window);
    auto k = rectOf(-0.5, p.yMin, 0.5, p.yMax);
    canvas.rect(k[0], k[1], k[2], k[3], t.window.mix(t.highlight, 0.12));
  }
  const int highlightRow = highlighted_ >= 0 ? rowOfTake(highlighted_) : -1;
  if (highlightRow >= 0) {
    const double y = rowCount - 1.0 - highlightRow;
    auto r = rectOf(p.xMin, y - 0.5, p.xMax, y + 0.5);
    canvas.rect(r[0], r[1], r[2], r[3], t.highlight.mix(t.background, 0.8));
  }
  // A faint line between participants' groups of rows.
  for (int ri = 1; ri < rowCount; ++ri) {
    const auto participantOfRow = [&](int r) {
      return participantTag(
          graph_.takes[static_cast<size_t>(rowList[static_cast<size_t>(r)].take)].participant);
    };
    if (participantOfRow(ri) == participantOfRow(ri - 1)) continue;
    const double yPt = f.py(rowCount - 1.0 - ri + 0.5);
    canvas.line({f.x, yPt}, {f.x + f.w, yPt},
                Stroke{t.axis.mix(t.background, 0.55), s.stepOutlinePt, figure::Dash::Dashed});
  }
  const SpeedRange range = speedRange();
  const Rgb neutral = t.mean.mix(t.background, 0.35);
  for (int ri = 0; ri < rowCount; ++ri) {
    const TakeAlignment& take =
        graph_.takes[static_cast<size_t>(rowList[static_cast<size_t>(ri)].take)];
    const double y = rowCount - 1.0 - ri;
    // Key steps last, so neighbours never cover their border.
    for (int pass = 0; pass < 2; ++pass) {
      for (const AlignedStep& step : take.steps) {
        const bool key = isKeyStep(take, step);
        if (key != (pass == 1)) continue;
        const double x = aligned ? step.alignedIndex : step.stepIndex;
        const auto r = rectOf(x - kHalfWidth, y - kHalfHeight, x + kHalfWidth, y + kHalfHeight);
        Rgb fill = options_.colourBySpeed
                       ? figure::speedColour(step.speedMps, range.minMps, range.maxMps)
                       : neutral;
        const bool rest = options_.showRestSteps && (step.fromRest || step.toRest) && !key;
        if (!step.kept) fill = fill.mix(t.background, t.droppedFade);
        if (rest) fill = fill.mix(t.background, 0.5);
        if (key) {
          canvas.rect(r[0], r[1], r[2], r[3], fill);
          // Hatch in the colour that contrasts with the fill, then a dark border inside the
          // step's rectangle (centred strokes would spill onto the neighbours).
          const Rgb ink = luminance(fill) < 0.35 ? Rgb{1, 1, 1} : Rgb{0, 0, 0};
          canvas.hatch(r[0], r[1], r[2], r[3], s.hatchSpacingPt, {ink, s.hatchLinePt});
          const double b = std::min(s.keyBorderPt, 0.25 * std::min(r[2], r[3]));
          canvas.rect(r[0] + b / 2, r[1] + b / 2, r[2] - b, r[3] - b, std::nullopt,
                      Stroke{Rgb{0, 0, 0}, b});
          canvas.element("key-step", take.take.name(), r[0], r[1], r[2], r[3]);
        } else {
          const Stroke outline{step.kept ? t.stepOutline : t.axis.mix(t.background, 0.55),
                               s.stepOutlinePt};
          canvas.rect(r[0], r[1], r[2], r[3], fill, outline);
          if (rest) {
            const double b = s.stepOutlinePt * 2;
            canvas.rect(r[0] + b / 2, r[1] + b / 2, r[2] - b, r[3] - b, std::nullopt,
                        Stroke{t.axis, b, figure::Dash::Dashed});
          }
          canvas.element(step.kept ? "step" : "dropped-step", take.take.name(), r[0], r[1], r[2],
                         r[3]);
        }
        if (step.edited) {
          drawEditedMark(canvas, r[0], r[1], r[2], r[3], t, s.stepOutlinePt);
          canvas.element("edited-step", take.take.name(), r[0], r[1], kEditedMarkWidth * r[2],
                         kEditedMarkHeight * r[3]);
        }
      }
    }
  }
  // The chosen step of the highlighted take, outlined outside its bar in the highlight colour
  // (over the neighbours' borders, so drawn last) in both panels.
  if (highlightRow >= 0 && highlightedStep_ >= 0) {
    const TakeAlignment& take =
        graph_.takes[static_cast<size_t>(rowList[static_cast<size_t>(highlightRow)].take)];
    const double y = rowCount - 1.0 - highlightRow;
    for (const AlignedStep& step : take.steps) {
      if (step.stepIndex != highlightedStep_) continue;
      const double x = aligned ? step.alignedIndex : step.stepIndex;
      const auto r = rectOf(x - kHalfWidth, y - kHalfHeight, x + kHalfWidth, y + kHalfHeight);
      const double b = 2.0 * s.keyBorderPt;
      canvas.rect(r[0] - b / 2, r[1] - b / 2, r[2] + b, r[3] + b, std::nullopt,
                  Stroke{t.highlight, b});
      canvas.element("highlighted-step", take.take.name(), r[0], r[1], r[2], r[3]);
    }
  }
  canvas.popClip();
  figure::Axis left;
  left.min = p.yMin;
  left.max = p.yMax;
  left.showLabels = false;  // the take names are drawn by the caller
  const std::string title =
      aligned ? firstFitting({"aligned step (key step = 0)", "aligned step (key = 0)",
                              "aligned step", "step"},
                             f.w, s.axisTitlePt, false)
              : firstFitting({"step index in the take", "step index", "step", "#"}, f.w,
                             s.axisTitlePt, false);
  figure::Axis bottom = figure::integerAxis(p.lo, p.hi, 0.6, 1, title);
  figure::thinTicks(bottom, f.w, false, s);
  figure::drawAxes(canvas, f, left, bottom, t);
}

std::optional<StepPick> StepBarsView::pick(StepPanel which, double x, double y) const {
  if (!shown(which)) return std::nullopt;
  const auto& rowList = rows();
  const int rowCount = static_cast<int>(rowList.size());
  const int row = static_cast<int>(std::lround(rowCount - 1.0 - y));
  if (row < 0 || row >= rowCount || std::abs(y - (rowCount - 1.0 - row)) > 0.5) return std::nullopt;
  const int takeIndex = rowList[static_cast<size_t>(row)].take;
  const TakeAlignment& take = graph_.takes[static_cast<size_t>(takeIndex)];
  const int column = static_cast<int>(std::lround(x));
  if (std::abs(x - column) > 0.5) return std::nullopt;
  for (size_t si = 0; si < take.steps.size(); ++si) {
    const AlignedStep& step = take.steps[si];
    const int sx = which == StepPanel::Before ? step.stepIndex : step.alignedIndex;
    if (sx != column) continue;
    StepPick pick;
    pick.panel = which;
    pick.takeIndex = takeIndex;
    pick.take = take.take;
    pick.stepIndex = step.stepIndex;
    pick.alignedIndex = step.alignedIndex;
    pick.stepSlot = static_cast<int>(si);
    pick.kept = step.kept;
    pick.isKey = isKeyStep(take, step);
    pick.edited = step.edited;
    pick.speedMps = step.speedMps;
    pick.startS = step.startS;
    pick.durationS = step.durationS;
    return pick;
  }
  return std::nullopt;
}

std::optional<std::pair<double, double>> StepBarsView::sceneToChart(StepPanel which, float xPx,
                                                                    float yPx) const {
  const Panel& p = panel(which);
  if (!shown(which) || !p.laidOut) return std::nullopt;
  double xPt = 0, yPt = 0;
  if (!sceneToPoints(xPx, yPx, xPt, yPt)) return std::nullopt;
  if (xPt < p.xPt || xPt > p.xPt + p.wPt || yPt < p.yPt || yPt > p.yPt + p.hPt) return std::nullopt;
  const figure::Frame f{p.xPt, p.yPt, p.wPt, p.hPt, p.xMin, p.xMax, p.yMin, p.yMax};
  return std::make_pair(f.dataX(xPt), f.dataY(yPt));
}

std::optional<StepPick> StepBarsView::pickAtScene(float xPx, float yPx) const {
  for (StepPanel which : {StepPanel::Before, StepPanel::After}) {
    const auto xy = sceneToChart(which, xPx, yPx);
    if (xy) return pick(which, xy->first, xy->second);
  }
  return std::nullopt;
}

std::optional<std::pair<float, float>> StepBarsView::stepCentreInScene(StepPanel which,
                                                                       int takeIndex,
                                                                       int stepSlot) const {
  const Panel& p = panel(which);
  if (!shown(which) || !p.laidOut) return std::nullopt;
  if (takeIndex < 0 || takeIndex >= static_cast<int>(graph_.takes.size())) return std::nullopt;
  const int row = rowOfTake(takeIndex);
  if (row < 0) return std::nullopt;
  const TakeAlignment& take = graph_.takes[static_cast<size_t>(takeIndex)];
  if (stepSlot < 0 || stepSlot >= static_cast<int>(take.steps.size())) return std::nullopt;
  const AlignedStep& step = take.steps[static_cast<size_t>(stepSlot)];
  const figure::Frame f{p.xPt, p.yPt, p.wPt, p.hPt, p.xMin, p.xMax, p.yMin, p.yMax};
  const double x = which == StepPanel::Before ? step.stepIndex : step.alignedIndex;
  const double y = static_cast<double>(rows().size()) - 1.0 - row;
  float xPx = 0, yPx = 0;
  if (!pointsToScene(f.px(x), f.py(y), xPx, yPx)) return std::nullopt;
  return std::make_pair(xPx, yPx);
}

std::vector<figure::LegendItem> StepBarsView::figureLegend() const {
  return legendItems(theme());
}

std::string StepBarsView::plottedCsv() const {
  std::string out =
      "take,label,mirrored,step_index,aligned_step,kept,key,speed_mps,start_s,duration_s\n";
  const auto quoted = [](const std::string& text) { return figure::csvQuoted(text); };
  const auto number = [](double v) { return figure::csvNumber(v); };
  for (const Row& row : rows()) {
    const TakeAlignment& take = graph_.takes[static_cast<size_t>(row.take)];
    for (const AlignedStep& step : take.steps) {
      out += quoted(take.take.name()) + "," + quoted(row.label) + "," +
             (take.take.mirrored ? "1" : "0") + "," + std::to_string(step.stepIndex) + "," +
             std::to_string(step.alignedIndex) + "," + (step.kept ? "1" : "0") + "," +
             (isKeyStep(take, step) ? "1" : "0") + "," + number(step.speedMps) + "," +
             number(step.startS) + "," + number(step.durationS) + "\n";
    }
  }
  return out;
}

}  // namespace stepgraph::views
