// The evaluation's report: Markdown sections, the JSON of every fold and the summary lines
// (EvaluationReport.h). The numbers come from analytics; this file words and lays them out.
#include "stepgraph/io/EvaluationReport.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "stepgraph/analytics/EvaluationSummary.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AnnotationsSummary.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::io {

namespace {

constexpr const char* kSchema = kEvaluationSchema;

std::string fmt(double v, int decimals = 3) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (!std::isfinite(v)) return "n/a";
  return fixedText(v, decimals);
}

std::string percent(double fraction) {
  return fmt(100.0 * fraction, 0) + " %";
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

std::string transitionName(const std::string& origin, const std::string& target) {
  return origin + ">" + target;
}

/// Transitions that have at least one fold, in name order.
FoldSelection only(const std::string& origin, const std::string& target) {
  FoldSelection s;
  s.origin = origin;
  s.target = target;
  return s;
}

/// "-3..+2" for a run of aligned steps.
std::string alignedRange(int first, int last) {
  auto signedText = [](int v) { return (v > 0 ? "+" : "") + std::to_string(v); };
  return first == last ? signedText(first) : signedText(first) + ".." + signedText(last);
}

std::string ratioText(const RatioInterval& r) {
  return fmt(r.ratio) + " [" + fmt(r.low) + ", " + fmt(r.high) + "]";
}

/// The ratios the report and the JSON give: the graph against both ramps, the paper's formula
/// against the step ramp, and the two ramps against each other.
constexpr std::pair<Predictor, Predictor> kRatios[] = {{Predictor::Endpoint, Predictor::Linear},
                                                       {Predictor::Endpoint, Predictor::LinearTime},
                                                       {Predictor::Literal, Predictor::Linear},
                                                       {Predictor::LinearTime, Predictor::Linear}};

/// Which side of a ratio predicts better, if the interval says so.
std::string reading(const RatioInterval& r) {
  if (!std::isfinite(r.ratio)) return "not measurable";
  if (r.high < 1.0) return std::string(predictorName(r.numerator)) + " predicts better";
  if (r.low > 1.0) return std::string(predictorName(r.denominator)) + " predicts better";
  return "no clear difference (the interval holds 1)";
}

/// The plain reading of a ratio and its interval.
std::string verdict(const RatioInterval& r) {
  if (!std::isfinite(r.ratio)) return "not measurable";
  if (r.high < 1.0) return "the graph is better";
  if (r.low > 1.0) return "the graph is worse";
  return "no clear difference (the interval holds 1)";
}

/// One sentence: does the graph beat this baseline, and by how much.
std::string verdictSentence(const RatioInterval& r) {
  const std::string base = predictorName(r.denominator);
  const std::string interval = "ratio " + fmt(r.ratio) + ", " + percent(r.level) + " interval [" +
                               fmt(r.low) + ", " + fmt(r.high) + "]";
  if (!std::isfinite(r.ratio)) return "Against **" + base + "**: nothing to compare.";
  const double change = std::abs(1.0 - r.ratio);
  const std::string direction = r.ratio <= 1.0 ? "lower" : "higher";
  if (r.high < 1.0) {
    return "Against **" + base + "**: the graph **wins**. Its interior RMSE is " + percent(change) +
           " lower (" + interval + ").";
  }
  if (r.low > 1.0) {
    return "Against **" + base + "**: the graph **loses**. Its interior RMSE is " +
           percent(change) + " higher (" + interval + ").";
  }
  return "Against **" + base + "**: **no clear winner**. The graph's interior RMSE is " +
         percent(change) + " " + direction + ", but the interval holds 1 (" + interval + ").";
}

/// The hand-written part of an existing report: everything from the marker line on. The
/// command regenerates what is above it and keeps this, so interpretation survives a rerun
/// (it says which run it was written from; the reader compares).
constexpr const char* kHandWrittenMarker =
    "<!-- Hand-written from here on: `stepgraph evaluate` keeps this part when it rewrites the "
    "report. -->";

std::string handWrittenPart(const std::string& path) {
  std::string text;
  try {
    text = io::readFileText(path);
  } catch (const std::exception&) {
    return {};
  }
  const size_t at = text.find(kHandWrittenMarker);
  return at == std::string::npos ? std::string() : text.substr(at);
}

// ---- Markdown sections --------------------------------------------------------------------

struct Report {
  const EvaluationResult& r;
  const EvaluationOptions& options;
  /// The same folds with the rest steps given as end steps (EvaluationOptions::restAnchors off).
  const EvaluationResult* withoutRestAnchors = nullptr;
  /// annotationsSummaryLine of the analysis, empty without annotations.
  std::string annotations;
  const EvaluationReportContext& context;
  std::ostringstream md;

  RatioInterval ratio(Predictor a, Predictor b, const FoldSelection& s = {}) const {
    return bootstrapRmseRatio(r.folds, a, b, options.bootstrap, s);
  }
  int counted() const {
    return static_cast<int>(std::count_if(r.folds.begin(), r.folds.end(),
                                          [](const FoldResult& f) { return f.counted(); }));
  }
};

void writeHeader(Report& rep) {
  const EvaluationResult& r = rep.r;
  const EvaluationReportContext& context = rep.context;
  rep.md << "# Evaluation: does the graph predict a real transition better than a ramp?\n\n"
         << "Leave-one-out over the real captures. Reproduce (from the repository root, after "
            "building):\n\n```\n"
         << context.command << "\n```\n\n"
         << "Generated " << utcNow() << " by stepgraph " << STEPGRAPH_VERSION << " in "
         << fmt(context.seconds, 1) << " s: " << context.loadedTakes << " takes loaded ("
         << context.failures.size() << " failed), " << r.analysedTakes
         << " analysed with their mirrored copies; " << r.heldOutCaptures
         << " captures held out one at a time, giving " << r.folds.size()
         << " folds (capture x transition), of which " << rep.counted()
         << " are counted (a graph remains without the capture, and the take has at least one "
            "interior step on it).\n\n";
  if (!rep.annotations.empty()) {
    rep.md << "Annotations applied (docs/annotations.md): " << rep.annotations << ". "
           << r.excludedCaptures << " excluded "
           << (r.excludedCaptures == 1 ? "capture is" : "captures are")
           << " neither held out nor in any fold's graph, bounds or clips.\n\n";
  }
}

void writeHeadline(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  md << "## Headline\n\n";
  const RatioInterval vsLinear = rep.ratio(Predictor::Endpoint, Predictor::Linear);
  const RatioInterval vsTime = rep.ratio(Predictor::Endpoint, Predictor::LinearTime);
  md << "Does the measured graph (the `endpoint` profile) predict a held-out take's interior "
        "step velocities better than a straight ramp between the same two end velocities?\n\n"
     << "- " << verdictSentence(vsLinear) << "\n"
     << "- " << verdictSentence(vsTime) << "\n\n";
  md << "Intervals: " << percent(vsLinear.level) << " percentile bootstrap over the "
     << vsLinear.captures << " counted captures (" << vsLinear.resamples
     << " resamples drawn with replacement, std::mt19937_64 seed " << vsLinear.seed
     << "; each drawn capture brings all its folds).\n\n";
  md << "| predictor | interior RMSE (m/s) | interior steps | folds | captures |\n"
        "|---|---:|---:|---:|---:|\n";
  for (Predictor p : kPredictors) {
    const PooledScore s = poolInterior(r.folds, p);
    md << "| " << predictorName(p) << " | " << fmt(s.rmseMps) << " | " << s.steps << " | "
       << s.folds << " | " << s.captures << " |\n";
  }
  md << "\n| ratio of interior RMSEs | ratio [" << percent(vsLinear.level)
     << " interval] | reading |\n|---|---|---|\n";
  for (const auto& [a, b] : kRatios) {
    const RatioInterval ri = rep.ratio(a, b);
    md << "| " << predictorName(a) << " / " << predictorName(b) << " | " << ratioText(ri) << " | "
       << reading(ri) << " |\n";
  }
  md << "\n";
}

void writeMethod(Report& rep) {
  rep.md << "## How it is measured\n\n"
            "- **Folds.** For every capture (a take and its mirrored copy: one performance) that "
            "has a transition window, the analysis is re-assembled without it: graphs, their "
            "trim windows, the per-action velocity bounds and the step clips all come from the "
            "other captures. Steps are detected once per take; a take's steps do not depend on "
            "other takes, so this equals re-running the analysis without the capture (a test "
            "checks it on these takes). One fold per (capture, transition of it).\n"
            "- **Compared steps.** The held-out take's transition window is aligned on its own key "
            "step (the Table I extreme) and trimmed to the *fold* graph's window; the kept steps "
            "the fold graph has a point on are compared with the graph at the **same aligned "
            "index** (key step = 0).\n"
            "- **Request.** v1 and vn are the take's velocities at its first and last compared "
            "step, each clamped into the velocity bounds of the action *its own step* is "
            "classified as (the bounds rebuilt without the capture), as the synthesis' guard "
            "would; a class without bounds is left unclamped.\n"
            "- **Score.** Every predictor meets or nearly meets the two end steps, so they are "
            "left out: the RMSE is over the **interior steps** only, pooled over folds (the root "
            "of the summed squared errors over the summed steps). A fold counts when it has at "
            "least one interior step (three or more compared steps).\n"
            "- **Predictors**, each from the same v1, vn and the fold graph's points on the "
            "compared steps:\n"
            "  - `endpoint`: v(s) = v1 + lambda' (m(s) - m(1)), lambda' = (vn - v1) / (m(n) - "
            "m(1)): the graph's shape through both ends (the synthesis' default; an offset form "
            "where the graph's ends are within 0.05 m/s).\n"
            "  - `literal`: the paper's equation (1), v(s) = lambda m(s), lambda = |v1 - vn| / "
            "|m(1) - m(n)|.\n"
            "  - `linear`: the straight ramp from v1 to vn over the step index (the baseline the "
            "paper rejects).\n"
            "  - `linear_time`: the straight ramp over elapsed time: each step gets the ramp's "
            "value at its midpoint, the steps lasting the fold graph's mean step durations.\n"
            "- **Ratio.** RMSE(graph) / RMSE(ramp) over the same interior steps: below 1 the "
            "graph predicts better. Its interval resamples captures, not folds or steps, since "
            "the folds of one capture (and its mirror) are not independent evidence.\n\n";
}

void writePerTransition(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  md << "## Per transition (interior RMSE, m/s)\n\n"
        "Intervals rest on few captures: with two or three, a percentile bootstrap can only "
        "span the range of their folds' ratios, so a narrow interval there is no sign of "
        "precision.\n\n"
        "| transition | counted folds | captures | interior steps |";
  for (Predictor p : kPredictors) md << " " << predictorName(p) << " |";
  md << " endpoint / linear | endpoint / linear_time | lowest |\n|---|---:|---:|---:|";
  for (size_t k = 0; k < std::size(kPredictors); ++k) md << "---:|";
  md << "---|---|---|\n";
  auto row = [&](const std::string& label, const FoldSelection& s) {
    std::vector<PooledScore> pooled;
    for (Predictor p : kPredictors) pooled.push_back(poolInterior(r.folds, p, s));
    if (pooled[0].folds == 0) return;
    double best = INFINITY;
    for (const PooledScore& p : pooled) best = std::min(best, p.rmseMps);
    md << "| " << label << " | " << pooled[0].folds << " | " << pooled[0].captures << " | "
       << pooled[0].steps << " |";
    std::string bestNames;
    for (size_t k = 0; k < pooled.size(); ++k) {
      // Equal as printed counts as tied (named together): a table must not bold one of two
      // equal numbers.
      const bool isBest = fmt(pooled[k].rmseMps) == fmt(best);
      md << " " << (isBest ? "**" : "") << fmt(pooled[k].rmseMps) << (isBest ? "**" : "") << " |";
      if (isBest)
        bestNames += (bestNames.empty() ? "" : " = ") + std::string(predictorName(kPredictors[k]));
    }
    md << " " << ratioText(rep.ratio(Predictor::Endpoint, Predictor::Linear, s)) << " | "
       << ratioText(rep.ratio(Predictor::Endpoint, Predictor::LinearTime, s)) << " | " << bestNames
       << " |\n";
  };
  for (const auto& [o, t] : foldTransitions(r)) row(transitionName(o, t), only(o, t));
  row("**all**", {});
  md << "\n";
}

void writeFoldWins(Report& rep) {
  std::ostringstream& md = rep.md;
  md << "## Fold by fold\n\n"
        "Counted folds where the graph's interior RMSE is lower, higher, or within 0.5 mm/s "
        "of the baseline's:\n\n"
        "| baseline | graph lower | graph higher | tied |\n|---|---:|---:|---:|\n";
  for (Predictor b : {Predictor::Linear, Predictor::LinearTime, Predictor::Literal}) {
    const FoldComparison c = compareFolds(rep.r.folds, Predictor::Endpoint, b);
    md << "| " << predictorName(b) << " | " << c.better << " | " << c.worse << " | " << c.tied
       << " |\n";
  }
  md << "\n";
}

void writeWhy(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  md << "## Why: the shape the graph adds, against the shape a take has\n\n"
        "Over the counted folds' interior steps, from the take's own unclamped end velocities "
        "(shape alone): the **take's bend** is how far the real take departs from its straight "
        "ramp (the ramp's whole error), the **graph's bend** how far the endpoint profile "
        "departs from that ramp (what the graph changes), and the **cosine** between the two "
        "says whether the graph bends the way the take does (1: same direction, 0: unrelated, "
        "-1: opposite). The graph beats the ramp on these steps exactly when the cosine "
        "exceeds half the ratio graph bend / take bend. *Partial means*: interior steps where "
        "the fold graph's mean averages only some of its captures (the others' windows do not "
        "reach the step), so neighbouring means may average different captures.\n\n"
        "| transition | interior steps | partial means | take's bend RMS (m/s) | graph's bend RMS "
        "(m/s) | cosine | needed to win | endpoint / linear, unclamped |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  auto row = [&](const std::string& label, const FoldSelection& s) {
    const FoldBends b = foldBends(r.folds, s);
    if (b.steps == 0) return;
    FoldSelection u = s;
    u.unclamped = true;
    const PooledScore e = poolInterior(r.folds, Predictor::Endpoint, u);
    const PooledScore l = poolInterior(r.folds, Predictor::Linear, u);
    md << "| " << label << " | " << b.steps << " | " << b.partial << " | " << fmt(b.takeRmsMps())
       << " | " << fmt(b.graphRmsMps()) << " | " << fmt(b.cosine(), 2) << " | "
       << fmt(b.takeRmsMps() > 0 ? 0.5 * b.graphRmsMps() / b.takeRmsMps() : NAN, 2) << " | "
       << fmt(l.rmseMps > 0 ? e.rmseMps / l.rmseMps : NAN) << " |\n";
  };
  for (const auto& [o, t] : foldTransitions(r)) row(transitionName(o, t), only(o, t));
  row("**all**", {});
  md << "\nThe whole data's measured graphs: how far each mean curve bends away from the chord "
        "between its end steps, against the standard deviation across captures at the same "
        "interior steps (a curve that bends less than captures scatter carries little shape "
        "a single take can be predicted by), and the range of its mean step durations (what "
        "separates `linear_time` from `linear`).\n\n"
        "| graph | captures | aligned steps | bend RMS (m/s) | spread RMS (m/s) | duration range "
        "(s) |\n|---|---:|---:|---:|---:|---:|\n";
  for (const TransitionShape& s : r.shapes) {
    md << "| " << transitionName(s.origin, s.target) << " | " << s.captures << " | " << s.points
       << " | " << fmt(s.bendRmsMps) << " | " << fmt(s.spreadRmsMps) << " | "
       << fmt(s.meanDurationRangeS) << " |\n";
  }
  md << "\n";
}

void writeRobustness(Report& rep) {
  std::ostringstream& md = rep.md;
  md << "## Robustness\n\n"
        "The headline ratios again, with the request left unclamped (the take's own end "
        "velocities), and with folds on a derived (inverted) graph left out.\n\n"
        "| folds | counted | endpoint / linear | endpoint / linear_time |\n|---|---:|---|---|\n";
  FoldSelection unclamped;
  unclamped.unclamped = true;
  FoldSelection measured;
  measured.measuredOnly = true;
  const std::vector<std::pair<std::string, FoldSelection>> rows = {
      {"as the headline", FoldSelection{}},
      {"request unclamped", unclamped},
      {"measured graphs only", measured}};
  for (const auto& [label, s] : rows) {
    const RatioInterval a = rep.ratio(Predictor::Endpoint, Predictor::Linear, s);
    const RatioInterval b = rep.ratio(Predictor::Endpoint, Predictor::LinearTime, s);
    md << "| " << label << " | " << a.folds << " | " << ratioText(a) << " | " << ratioText(b)
       << " |\n";
  }
  if (rep.withoutRestAnchors) {
    // The rest steps as given end steps: what the comparison says without the rest extension's
    // request (0 m/s at the rest) and on the gait-to-gait steps alone.
    const auto& folds = rep.withoutRestAnchors->folds;
    const RatioInterval a =
        bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::Linear, rep.options.bootstrap);
    const RatioInterval b = bootstrapRmseRatio(folds, Predictor::Endpoint, Predictor::LinearTime,
                                               rep.options.bootstrap);
    md << "| rest steps given as end steps (no rest anchor) | " << a.folds << " | " << ratioText(a)
       << " | " << ratioText(b) << " |\n";
  }
  md << "\n";
}

std::string foldNote(const FoldResult& f) {
  std::vector<std::string> parts;
  if (!f.note.empty()) parts.push_back(f.note);
  if (f.graphAvailable && !f.alignedSteps.empty() && f.interiorSteps() == 0) {
    parts.push_back("no interior step");
  }
  if (f.derivedGraph) parts.push_back("derived graph");
  auto clampNote = [&](const char* which, const ClampedVelocity& c, double real) {
    if (c.clamped) {
      parts.push_back(std::string(which) + " clamped into " + c.action + " [" + fmt(c.minMps, 2) +
                      ", " + fmt(c.maxMps, 2) + "] from " + fmt(real, 2));
    } else if (c.unchecked && !c.action.empty()) {
      parts.push_back(std::string(which) + ": no bounds for " + c.action);
    }
  };
  if (f.graphAvailable && !f.alignedSteps.empty()) {
    clampNote("v1", f.from, f.vFromMps);
    clampNote("vn", f.to, f.vToMps);
  }
  if (f.trimmedSteps > 0) parts.push_back(std::to_string(f.trimmedSteps) + " trimmed");
  if (f.uncoveredSteps > 0) parts.push_back(std::to_string(f.uncoveredSteps) + " off the graph");
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

void writePerFold(Report& rep) {
  std::ostringstream& md = rep.md;
  md << "## Per fold\n\n"
        "*Fold graph*: captures left in the graph without the held-out one, and its trim "
        "window (steps before / after the key). *Compared*: the take's aligned steps on it. "
        "RMSEs are over the interior steps. *NN*: the aligned window the synthesis' nearest "
        "neighbour would choose for this target velocity (= when it matches the compared "
        "steps).\n\n"
        "| take | transition | fold graph | compared | interior | request v1 -> vn (m/s) |";
  for (Predictor p : kPredictors) md << " " << predictorName(p) << " |";
  md << " NN | note |\n|---|---|---|---|---:|---|";
  for (size_t k = 0; k < std::size(kPredictors); ++k) md << "---:|";
  md << "---|---|\n";
  for (const FoldResult& f : rep.r.folds) {
    md << "| " << f.take << " | " << transitionName(f.origin, f.target) << " | ";
    if (f.graphAvailable) {
      md << f.graphCaptures.size() << ", -" << f.graphStepsBefore << "/+" << f.graphStepsAfter;
    } else {
      md << "-";
    }
    md << " | "
       << (f.alignedSteps.empty() ? std::string("-")
                                  : alignedRange(f.alignedSteps.front(), f.alignedSteps.back()))
       << " | " << f.interiorSteps() << " | "
       << (f.alignedSteps.empty() ? std::string("-")
                                  : fmt(f.from.speedMps, 2) + " -> " + fmt(f.to.speedMps, 2))
       << " |";
    for (Predictor p : kPredictors) {
      const PredictorScore* s = f.score(p);
      md << " " << (s != nullptr && f.counted() ? fmt(s->interiorRmseMps) : std::string("-"))
         << " |";
    }
    std::string nn = "-";
    if (f.graphAvailable && !f.alignedSteps.empty()) {
      const bool same = f.nearestFirstAligned == f.alignedSteps.front() &&
                        f.nearestLastAligned == f.alignedSteps.back();
      nn = same ? "=" : alignedRange(f.nearestFirstAligned, f.nearestLastAligned);
    }
    md << " " << nn << " | " << foldNote(f) << " |\n";
  }
  md << "\n";
}

void writeNotCounted(Report& rep) {
  std::ostringstream& md = rep.md;
  const FoldFacts facts = foldFacts(rep.r.folds);
  auto list = [&](const std::map<std::string, std::vector<std::string>>& m) {
    int n = 0;
    std::string text;
    for (const auto& [pair, takes] : m) {
      n += static_cast<int>(takes.size());
      text += (text.empty() ? "" : "; ") + pair + " x" + std::to_string(takes.size());
    }
    return std::to_string(n) + (text.empty() ? "" : " (" + text + ")");
  };
  md << "## Folds not counted, and other facts\n\n"
     << "- No graph without the capture (it was the only one of its transition): "
     << list(facts.noGraph) << ".\n"
     << "- Fewer than three compared steps, so no interior step: " << list(facts.noInterior)
     << ". There the endpoint profile and both ramps ask for the same two velocities, the "
        "request's, so such a fold cannot tell the graph from a ramp.\n"
     << "- Clamped request (an end velocity outside its own step class's bounds without the "
        "capture): "
     << facts.clampedFolds << " folds, " << facts.clampedCounted << " of them counted.\n"
     << "- The synthesis' nearest-neighbour step window equals the compared steps on "
     << facts.nearestSame << " of " << facts.nearestFolds
     << " folds. The profiles above are computed on the compared steps, so the step count "
        "does not enter the comparison; motion synthesis (below) uses its own.\n\n";
}

void writeMotion(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  md << "## Motion quality of the synthesised transitions\n\n"
        "Each fold's request, synthesised from the table without the capture with the endpoint, "
        "literal and linear profiles and the synthesis' own step count. Per transition and "
        "profile: achieved velocity against the real take on the aligned steps both have; "
        "foot skating per contact after the IK foot lock and before it; the largest joint "
        "angular-velocity jump at a seam against the largest inside the clips (means over "
        "motions with a seam; *rough seams* counts those whose seam jump exceeds their "
        "interior jump); the deepest ground penetration; time per synthesis. Per-fold values "
        "are in the JSON.\n\n"
        "| transition | profile | motions | with seams | achieved vs real (m/s) | skating mean "
        "(cm/contact) | largest slide (cm) | before the foot lock (cm) | seam jump (rad/s) | "
        "interior jump (rad/s) | rough seams | deepest penetration (cm) | ms |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const MotionSummaries summary = summariseMotion(r.folds);
  // Sorted and once each, as a reader scans them.
  std::set<std::string> failures;
  for (const MotionFailure& f : summary.failures) {
    failures.insert(f.take + " (" + transitionName(f.origin, f.target) + ", " +
                    profileKindName(f.profile) + "): " + f.error);
  }
  auto row = [&](const std::string& label, ProfileKind k, const MotionSummary& s) {
    const double n = s.motions, seams = s.withSeams;
    md << "| " << label << " | " << profileKindName(k) << " | " << s.motions << " | " << s.withSeams
       << " | " << fmt(s.achievedMotions ? std::sqrt(s.achieved2 / s.achievedMotions) : NAN)
       << " | " << fmt(s.skatingCm / n, 2) << " | " << fmt(s.maxSkatingCm, 2) << " | "
       << fmt(s.beforeIkCm / n, 1) << " | "
       << (s.withSeams ? fmt(s.seamRadPs / seams, 1) : std::string("n/a")) << " | "
       << (s.withSeams ? fmt(s.interiorRadPs / seams, 1) : std::string("n/a")) << " | "
       << s.roughSeams << " | " << fmt(s.maxPenetrationCm, 2) << " | " << fmt(s.milliseconds / n, 1)
       << " |\n";
  };
  for (const auto& [key, sum] : summary.byTransition) row(key.first, key.second, sum);
  for (const auto& [kind, sum] : summary.all) row("**all**", kind, sum);
  md << "\n*Achieved vs real* is the root mean square of the per-motion RMSEs. "
     << summary.labelClamped
     << " endpoint motions had their request clamped again by the synthesis' own validation, "
        "which checks the origin and target labels' bounds rather than each step's class. "
        "Skating is measured on the contact intervals of the source clips' own contact "
        "detector, carried through the blend; raw captures slide several centimetres per "
        "contact by the same measure (heel strike and toe-off frames at the ends of the "
        "intervals). Penetration is relative to the detector's floor, so a few millimetres "
        "are normal. Times include the first loads of clip sources, which later syntheses "
        "find cached.\n";
  if (!failures.empty()) {
    md << "\n### Synthesis failures\n\n";
    for (const auto& line : failures) md << "- " << line << "\n";
  }
  md << "\n";
}

void writeJsonFields(Report& rep) {
  rep.md << "## JSON output (`--json`, schema `" << kSchema
         << "`)\n\n"
            "- `schema`; `annotations`: null, or what the annotations did {`file`, `sha256`, "
            "`excluded_takes`, `contact_edits`, `edited_steps`, `label_overrides`, "
            "`excluded_captures` (left out of the folds)}; `design`: `score` (`interior_rmse`), "
            "`clamp` (`step_class`), "
            "`bootstrap` {`unit`: `capture`, `resamples`, `seed`, `level`}; `predictors`: names "
            "in column order.\n"
            "- `headline`: per predictor {`rmse_mps`, `steps`, `folds`, `captures`} pooled over "
            "the counted folds' interior steps; `ratios`: [{`numerator`, `denominator`, `ratio`, "
            "`low`, `high`, `captures`, `folds`, `steps`}] for endpoint/linear, "
            "endpoint/linear_time, literal/linear and linear_time/linear; `per_transition`: the "
            "same per transition {`origin`, `target`, `headline`, `ratios`}.\n"
            "- `folds[]`: `take` (the held-out capture), `participant`, `origin`, `target`, "
            "`window` (index of the take's transition), `counted`, `graph_available`, "
            "`derived_graph`, `graph_captures` (captures in the fold graph, never the held-out "
            "one), `graph_clips`, `graph_steps_before` / `graph_steps_after` (its trim window), "
            "`window_steps`, `key_step_index`, `trimmed_steps`, `uncovered_steps`, "
            "`aligned_steps` (the compared steps), `real_mps`, `step_classes`, `graph_mean_mps`, "
            "`graph_mean_duration_s`, `graph_captures_per_step` (all per compared step), "
            "`interior_steps`, `v_from_mps` / "
            "`v_to_mps` (real), `request_from` / `request_to` {`mps`, `class`, `clamped`, "
            "`unchecked`, `min_mps`, `max_mps`}, `nearest_neighbour` {`first_aligned`, "
            "`last_aligned`, `take`}, `predictors[]` {`name`, `predicted_mps`, "
            "`predicted_unclamped_mps` (per compared step), `interior_rmse_mps`, "
            "`interior_unclamped_rmse_mps`, `rmse_mps` (all compared steps)}, `motion[]` "
            "{`profile`, `synthesised`, `error`, `synthetic_steps`, `label_clamped`, "
            "`achieved_rmse_mps`, `achieved_vs_wanted_rmse_mps`, `skating_mean_cm`, "
            "`skating_max_cm`, `skating_before_ik_mean_cm`, `seam_jump_radps`, "
            "`interior_jump_radps`, `penetration_max_cm`, `milliseconds`}, `note`.\n"
            "- Numbers that do not exist (an RMSE without interior steps) are `null`.\n\n";
}

// ---- JSON ---------------------------------------------------------------------------------

using Json = nlohmann::ordered_json;

Json num(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json numbers(const std::vector<double>& values) {
  Json out = Json::array();
  for (double v : values) out.push_back(num(v));
  return out;
}

Json clampedJson(const ClampedVelocity& c) {
  Json j;
  j["mps"] = num(c.speedMps);
  j["class"] = c.action;
  j["clamped"] = c.clamped;
  j["unchecked"] = c.unchecked;
  j["min_mps"] = num(c.minMps);
  j["max_mps"] = num(c.maxMps);
  return j;
}

Json summaryJson(const EvaluationResult& r, const EvaluationOptions& options,
                 const FoldSelection& s) {
  Json j;
  j["headline"] = Json::object();
  for (Predictor p : kPredictors) {
    const PooledScore pooled = poolInterior(r.folds, p, s);
    j["headline"][predictorName(p)] = {{"rmse_mps", num(pooled.rmseMps)},
                                       {"steps", pooled.steps},
                                       {"folds", pooled.folds},
                                       {"captures", pooled.captures}};
  }
  j["ratios"] = Json::array();
  for (const auto& [a, b] : kRatios) {
    const RatioInterval ri = bootstrapRmseRatio(r.folds, a, b, options.bootstrap, s);
    j["ratios"].push_back({{"numerator", predictorName(a)},
                           {"denominator", predictorName(b)},
                           {"ratio", num(ri.ratio)},
                           {"low", num(ri.low)},
                           {"high", num(ri.high)},
                           {"captures", ri.captures},
                           {"folds", ri.folds},
                           {"steps", ri.steps}});
  }
  return j;
}

Json foldJson(const FoldResult& f) {
  Json j;
  j["take"] = f.take;
  j["participant"] = f.participant;
  j["origin"] = f.origin;
  j["target"] = f.target;
  j["window"] = f.window;
  j["counted"] = f.counted();
  j["graph_available"] = f.graphAvailable;
  j["derived_graph"] = f.derivedGraph;
  j["graph_captures"] = f.graphCaptures;
  j["graph_clips"] = f.graphClips;
  j["graph_steps_before"] = f.graphStepsBefore;
  j["graph_steps_after"] = f.graphStepsAfter;
  j["window_steps"] = f.windowSteps;
  j["key_step_index"] = f.keyStepIndex;
  j["trimmed_steps"] = f.trimmedSteps;
  j["uncovered_steps"] = f.uncoveredSteps;
  j["aligned_steps"] = f.alignedSteps;
  j["real_mps"] = numbers(f.realMps);
  j["step_classes"] = f.stepClasses;
  j["graph_mean_mps"] = numbers(f.graphMeanMps);
  j["graph_mean_duration_s"] = numbers(f.graphMeanDurationS);
  j["graph_captures_per_step"] = f.graphCaptureCounts;
  j["interior_steps"] = f.interiorSteps();
  j["rest_before"] = f.anchors.restBefore;
  j["rest_after"] = f.anchors.restAfter;
  j["v_from_mps"] = num(f.vFromMps);
  j["v_to_mps"] = num(f.vToMps);
  j["request_from"] = clampedJson(f.from);
  j["request_to"] = clampedJson(f.to);
  j["nearest_neighbour"] = {{"first_aligned", f.nearestFirstAligned},
                            {"last_aligned", f.nearestLastAligned},
                            {"take", f.nearestTake ? f.nearestTake->name() : std::string()}};
  j["predictors"] = Json::array();
  for (const PredictorScore& s : f.predictors) {
    j["predictors"].push_back({{"name", predictorName(s.predictor)},
                               {"predicted_mps", numbers(s.predictedMps)},
                               {"predicted_unclamped_mps", numbers(s.predictedUnclampedMps)},
                               {"interior_rmse_mps", num(s.interiorRmseMps)},
                               {"interior_unclamped_rmse_mps", num(s.interiorUnclampedRmseMps)},
                               {"rmse_mps", num(s.rmseMps)}});
  }
  j["motion"] = Json::array();
  for (const MotionScore& s : f.motion) {
    j["motion"].push_back({{"profile", profileKindName(s.kind)},
                           {"synthesised", s.synthesised},
                           {"error", s.error},
                           {"synthetic_steps", s.syntheticSteps},
                           {"label_clamped", s.labelClamped},
                           {"achieved_rmse_mps", num(s.achievedRmseMps)},
                           {"achieved_vs_wanted_rmse_mps", num(s.velocityErrorRmseMps)},
                           {"skating_mean_cm", num(s.skatingMeanCm)},
                           {"skating_max_cm", num(s.skatingMaxCm)},
                           {"skating_before_ik_mean_cm", num(s.skatingBeforeIkMeanCm)},
                           {"seam_jump_radps", num(s.seamJumpRadPs)},
                           {"interior_jump_radps", num(s.interiorJumpRadPs)},
                           {"penetration_max_cm", num(s.penetrationMaxCm)},
                           {"milliseconds", num(s.milliseconds)}});
  }
  j["note"] = f.note;
  return j;
}

Json toJson(const EvaluationResult& r, const EvaluationOptions& options,
            const AnalysisResult& analysis) {
  Json j;
  j["schema"] = kSchema;
  if (analysis.annotations.active()) {
    j["annotations"] = annotationsSummaryJson(analysis);
    j["annotations"]["excluded_captures"] = r.excludedCaptures;
  } else {
    j["annotations"] = nullptr;
  }
  j["design"] = {{"score", "interior_rmse"},
                 {"clamp", "step_class"},
                 {"bootstrap",
                  {{"unit", "capture"},
                   {"resamples", options.bootstrap.resamples},
                   {"seed", options.bootstrap.seed},
                   {"level", options.bootstrap.level}}}};
  j["predictors"] = Json::array();
  for (Predictor p : kPredictors) j["predictors"].push_back(predictorName(p));
  const Json all = summaryJson(r, options, {});
  j["headline"] = all["headline"];
  j["ratios"] = all["ratios"];
  j["per_transition"] = Json::array();
  for (const auto& [o, t] : foldTransitions(r)) {
    Json pt = summaryJson(r, options, only(o, t));
    j["per_transition"].push_back(
        {{"origin", o}, {"target", t}, {"headline", pt["headline"]}, {"ratios", pt["ratios"]}});
  }
  j["folds"] = Json::array();
  for (const FoldResult& f : r.folds) j["folds"].push_back(foldJson(f));
  return j;
}

}  // namespace

std::string evaluationMarkdown(const EvaluationResult& r, const EvaluationOptions& options,
                               const EvaluationResult* withoutRestAnchors,
                               const AnalysisResult& analysis,
                               const EvaluationReportContext& context) {
  Report rep{r,
             options,
             withoutRestAnchors,
             analysis.annotations.active() ? annotationsSummaryLine(analysis) : std::string(),
             context,
             {}};
  writeHeader(rep);
  writeHeadline(rep);
  writeMethod(rep);
  writePerTransition(rep);
  writeFoldWins(rep);
  writeWhy(rep);
  writeRobustness(rep);
  writePerFold(rep);
  writeNotCounted(rep);
  if (options.synthesiseMotion) writeMotion(rep);
  writeJsonFields(rep);
  if (!context.failures.empty()) {
    rep.md << "## Takes that did not load\n\n";
    for (const auto& f : context.failures) rep.md << "- " << f.text() << "\n";
    rep.md << "\n";
  }
  return rep.md.str();
}

std::string withHandWrittenPart(const std::string& markdown, const std::string& path) {
  const std::string kept = handWrittenPart(path);
  return markdown + (kept.empty() ? std::string(kHandWrittenMarker) + "\n" : kept);
}

std::string evaluationJson(const EvaluationResult& result, const EvaluationOptions& options,
                           const AnalysisResult& analysis) {
  return toJson(result, options, analysis).dump(2, ' ', false, Json::error_handler_t::replace) +
         "\n";
}

std::string evaluationSummary(const EvaluationResult& result, const EvaluationOptions& options,
                              double seconds, const std::string& wrote) {
  std::ostringstream out;
  const int counted = static_cast<int>(std::count_if(
      result.folds.begin(), result.folds.end(), [](const FoldResult& f) { return f.counted(); }));
  out << "counted " << counted << " of " << result.folds.size() << " folds ("
      << result.heldOutCaptures << " captures) in " << fmt(seconds, 1) << " s; wrote " << wrote
      << "\n";
  for (Predictor p : kPredictors) {
    const PooledScore s = poolInterior(result.folds, p);
    out << "  " << predictorName(p) << ": interior RMSE " << fmt(s.rmseMps) << " m/s over "
        << s.steps << " steps\n";
  }
  for (Predictor b : {Predictor::Linear, Predictor::LinearTime}) {
    const RatioInterval ri =
        bootstrapRmseRatio(result.folds, Predictor::Endpoint, b, options.bootstrap);
    out << "  endpoint / " << predictorName(b) << ": " << ratioText(ri) << " (" << verdict(ri)
        << ")\n";
  }
  return out.str();
}

}  // namespace stepgraph::io
