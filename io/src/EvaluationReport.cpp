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
#include "stepgraph/analytics/TableI.h"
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

/// The graph against the strongest baseline of the same folds: the comparison the headline,
/// the tables and the summary line all make.
struct AgainstStrongest {
  Predictor base;
  RatioInterval ratio;
};
AgainstStrongest againstStrongest(const std::vector<FoldResult>& folds,
                                  const BootstrapOptions& bootstrap, const FoldSelection& s) {
  const Predictor base = strongestBaseline(folds, s);
  return {base, bootstrapRmseRatio(folds, Predictor::Endpoint, base, bootstrap, s)};
}

/// The ratios the report and the JSON give: the graph against every baseline, the paper's
/// formula against the step ramp, and the two ramps against each other.
constexpr std::pair<Predictor, Predictor> kRatios[] = {
    {Predictor::Endpoint, Predictor::Linear},   {Predictor::Endpoint, Predictor::LinearTime},
    {Predictor::Endpoint, Predictor::RampHold}, {Predictor::Endpoint, Predictor::NearestTake},
    {Predictor::Literal, Predictor::Linear},    {Predictor::LinearTime, Predictor::Linear}};

FoldSelection restFilter(RestFilter rest) {
  FoldSelection s;
  s.rest = rest;
  return s;
}

/// The slices of the folds every headline figure is given for: the transitions between gaits
/// (the headline), the rest transitions with their rest anchors and with the rest steps as end
/// steps, and all transitions both ways. `anchored`: the folds with rest anchors; `plain`: the
/// same folds with the rest steps as end steps (may be null).
struct Slice {
  std::string label;
  const std::vector<FoldResult>* folds;
  FoldSelection selection;
};
std::vector<Slice> slices(const EvaluationResult& anchored, const EvaluationResult* plain) {
  std::vector<Slice> out;
  out.push_back(
      {"between gaits (the headline)", &anchored.folds, restFilter(RestFilter::BetweenGaits)});
  out.push_back(
      {"from or to rest, rest anchors", &anchored.folds, restFilter(RestFilter::RestOnly)});
  if (plain != nullptr) {
    out.push_back({"from or to rest, rest steps as end steps", &plain->folds,
                   restFilter(RestFilter::RestOnly)});
  }
  out.push_back({"all, rest anchors", &anchored.folds, FoldSelection{}});
  if (plain != nullptr) out.push_back({"all, rest steps as end steps", &plain->folds, {}});
  return out;
}

/// "participants" or "captures": what the bootstrap draws.
std::string unitsName(const EvaluationResult& r) {
  return r.foldUnit == FoldUnit::Capture && !r.testSet ? "captures" : "participants";
}

/// " +" when the interval lies below 1, " -" above, "" when it holds 1.
std::string mark(const RatioInterval& r) {
  if (!std::isfinite(r.ratio)) return "";
  if (r.high < 1.0) return " +";
  if (r.low > 1.0) return " -";
  return "";
}

/// The plain reading of a ratio and its interval.
std::string verdict(const RatioInterval& r) {
  if (!std::isfinite(r.ratio)) return "not measurable";
  if (r.high < 1.0) return "the graph is better";
  if (r.low > 1.0) return "the graph is worse";
  return "no clear difference (the interval holds 1)";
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
  rep.md << "# Evaluation: does the graph predict a real transition better than a baseline?\n\n";
  if (r.testSet) {
    rep.md << "Fitted on one dataset, scored on another (no refitting). Reproduce (from the "
              "repository root, after building):\n\n```\n";
  } else {
    rep.md << "Leave one " << foldUnitName(r.foldUnit)
           << " out over the real captures. Reproduce (from the repository root, after "
              "building):\n\n```\n";
  }
  rep.md << context.command << "\n```\n\n";
  if (context.reproducible) {
    rep.md << "Generated by stepgraph " << STEPGRAPH_VERSION;
  } else {
    rep.md << "Generated " << utcNow() << " by stepgraph " << STEPGRAPH_VERSION << " in "
           << fmt(context.seconds, 1) << " s";
  }
  rep.md << ": " << context.loadedTakes << " takes loaded (" << context.failures.size()
         << " failed), " << r.analysedTakes << " analysed with their mirrored copies; ";
  if (r.testSet) {
    rep.md << r.heldOutCaptures << " test captures scored against one analysis of the training "
           << "takes";
  } else {
    rep.md << r.heldOutCaptures << " captures with a transition held out in " << r.heldOutGroups
           << " folds (one per " << foldUnitName(r.foldUnit) << ")";
  }
  rep.md << ", giving " << r.folds.size() << " scored transitions (capture x transition), of which "
         << rep.counted()
         << " are counted (a graph remains without the held-out group, and the take has at "
            "least one interior step on it).\n\n"
            "The step detector's thresholds were tuned on these same takes "
            "(docs/step-detection.md): the held-out folds keep each capture out of its graph, "
            "bounds and baselines, not out of the detector's design.\n\n";
  if (!rep.annotations.empty()) {
    rep.md << "Annotations applied (docs/annotations.md): " << rep.annotations << ". "
           << r.excludedCaptures << " excluded "
           << (r.excludedCaptures == 1 ? "capture is" : "captures are")
           << " neither held out nor in any fold's graph, bounds or clips.\n\n";
  }
}

/// What the graph buys over a baseline, in words.
std::string buys(const RatioInterval& r, const std::string& base) {
  if (!std::isfinite(r.ratio)) return "nothing to compare";
  const std::string interval = "ratio " + fmt(r.ratio) + ", " + percent(r.level) + " interval [" +
                               fmt(r.low) + ", " + fmt(r.high) + "]";
  const double change = std::abs(1.0 - r.ratio);
  if (r.high < 1.0) {
    return "the graph's error is " + percent(change) + " lower than " + base +
           "'s, and the interval says so (" + interval + ")";
  }
  if (r.low > 1.0) {
    return "the graph's error is " + percent(change) + " higher than " + base + "'s (" + interval +
           "): it buys nothing over it";
  }
  return "the graph's error is " + percent(change) + " " + (r.ratio <= 1.0 ? "lower" : "higher") +
         " than " + base + "'s, but the interval holds 1 (" + interval +
         "): no measurable gain over it";
}

void writeHeadline(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  md << "## Headline\n\n"
        "Does the measured graph (the `endpoint` profile) predict a held-out take's interior "
        "step velocities better than the strongest baseline built from the same training "
        "takes? The headline is over the transitions between gaits (neither end at rest), "
        "where no rest anchor helps; the transitions from stand or to stop get their own "
        "lines, with their rest anchors and with the rest steps given as end steps.\n\n";
  for (const Slice& slice : slices(r, rep.withoutRestAnchors)) {
    const auto [base, ri] = againstStrongest(*slice.folds, rep.options.bootstrap, slice.selection);
    if (ri.folds == 0) {
      md << "- **" << slice.label << "**: no counted fold.\n";
      continue;
    }
    md << "- **" << slice.label << "** (" << ri.folds << " folds, " << ri.units << " "
       << unitsName(r) << ", " << ri.steps << " interior steps): the strongest baseline is `"
       << predictorName(base) << "`; " << buys(ri, "`" + std::string(predictorName(base)) + "`")
       << "."
       << (ri.units < 5 ? " With " + std::to_string(ri.units) + " " + unitsName(r) +
                              " the interval can only span their own values: no sign of "
                              "precision."
                        : std::string())
       << "\n";
  }
  md << "\nIntervals: " << percent(rep.options.bootstrap.level) << " percentile bootstrap over "
     << unitsName(r) << " (" << rep.options.bootstrap.resamples
     << " resamples drawn with replacement, std::mt19937_64 seed " << rep.options.bootstrap.seed
     << "; each drawn " << (unitsName(r) == "captures" ? "capture" : "participant")
     << " brings all its folds). The strongest baseline is chosen on the same folds, after the "
        "fact: the comparison is the graph's hardest.\n\n";
  md << "| predictor |";
  const std::vector<Slice> all = slices(r, rep.withoutRestAnchors);
  for (const Slice& slice : all) md << " " << slice.label << " |";
  md << "\n|---|";
  for (size_t k = 0; k < all.size(); ++k) md << "---:|";
  md << "\n";
  for (Predictor p : kPredictors) {
    md << "| " << predictorName(p) << " |";
    for (const Slice& slice : all)
      md << " " << fmt(poolInterior(*slice.folds, p, slice.selection).rmseMps) << " |";
    md << "\n";
  }
  md << "| *interior steps* |";
  for (const Slice& slice : all)
    md << " " << poolInterior(*slice.folds, Predictor::Endpoint, slice.selection).steps << " |";
  md << "\n| *folds* |";
  for (const Slice& slice : all)
    md << " " << poolInterior(*slice.folds, Predictor::Endpoint, slice.selection).folds << " |";
  md << "\n| *" << unitsName(r) << "* |";
  for (const Slice& slice : all)
    md << " " << poolInterior(*slice.folds, Predictor::Endpoint, slice.selection).units << " |";
  md << "\n\nInterior RMSE (m/s) pooled over the counted folds.\n\n"
     << "| ratio of interior RMSEs |";
  for (const Slice& slice : all) md << " " << slice.label << " |";
  md << "\n|---|";
  for (size_t k = 0; k < all.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& [a, b] : kRatios) {
    md << "| " << predictorName(a) << " / " << predictorName(b) << " |";
    for (const Slice& slice : all) {
      const RatioInterval ri =
          bootstrapRmseRatio(*slice.folds, a, b, rep.options.bootstrap, slice.selection);
      md << " " << (ri.folds == 0 ? std::string("-") : ratioText(ri) + mark(ri)) << " |";
    }
    md << "\n";
  }
  md << "\nRatio [" << percent(rep.options.bootstrap.level)
     << " interval]; below 1 the first predicts better. + : the interval lies below 1; - : "
        "above 1; no mark: it holds 1.\n\n";
}

void writeMethod(Report& rep) {
  rep.md << "## How it is measured\n\n"
            "- **Folds.** ";
  if (rep.r.testSet) {
    rep.md << "One analysis of the training takes (`--train`): graphs, their trim windows, the "
              "per-action velocity bounds, the step clips and the baselines' statistics. Every "
              "test take (`--test`) is scored against it; nothing is refitted, and a capture in "
              "both sets is refused. ";
  } else if (rep.r.foldUnit == FoldUnit::Participant) {
    rep.md << "For every participant with a transition take, the analysis is re-assembled "
              "without all of that participant's captures (a take and its mirrored copy are "
              "one capture): graphs, their trim windows, the per-action velocity bounds, the "
              "step clips and the baselines' statistics all come from the other participants. "
              "`--folds capture` holds out one capture at a time instead (the same "
              "performer's other takes then stay in the training set). ";
  } else {
    rep.md << "For every capture (a take and its mirrored copy) with a transition window, the "
              "analysis is re-assembled without it (`--folds capture`): graphs, trim windows, "
              "bounds, step clips and the baselines' statistics come from the other captures, "
              "the same performer's other takes included. ";
  }
  rep.md << "Steps are detected once per take; a take's steps do not depend on other takes, so "
            "this equals re-running the analysis without the group (a test checks it on these "
            "takes). One scored transition per (held-out capture, transition of it).\n"
            "- **Compared steps.** The held-out take's transition window is aligned on its own "
            "key step (the Table I extreme) and trimmed to the *fold* graph's window; the kept "
            "steps the fold graph has a point on are compared with the graph at the **same "
            "aligned index** (key step = 0).\n"
            "- **Request.** v1 and vn are the take's velocities at its first and last compared "
            "step, each clamped into the velocity bounds of the action *its own step* is "
            "classified as (the bounds rebuilt without the group); a class without bounds is "
            "left unclamped. **Rest anchors**: from stand (to stop) the request is the rest's "
            "0 m/s before the step out of rest (after the step into it), which is then "
            "predicted; *rest steps as end steps* gives that step's own velocity instead, as "
            "for any other end step.\n"
            "- **Score.** The RMSE over the **interior steps** only (those neither end velocity "
            "fixes), pooled over folds (the root of the summed squared errors over the summed "
            "steps). A transition counts when it has at least one interior step.\n"
            "- **The graph**: `endpoint`, v(s) = v1 + lambda' (m(s) - m(1)), lambda' = (vn - "
            "v1) / (m(n) - m(1)): the fold graph's mean m through both ends (the synthesis' "
            "default; an offset form where the graph's ends are within 0.05 m/s). `literal` is "
            "the paper's equation (1), v(s) = lambda m(s), lambda = |v1 - vn| / |m(1) - m(n)|, "
            "for reference.\n"
            "- **Baselines**, each from the same v1 and vn and the training takes only:\n"
            "  - `linear`: the straight ramp from v1 to vn over the step index (the baseline the "
            "paper rejects).\n"
            "  - `linear_time`: the straight ramp over elapsed time: each step gets the ramp's "
            "value at its midpoint, the steps lasting the fold graph's mean step durations.\n"
            "  - `ramp_hold`: hold v1, ramp, hold vn. Every training take of the transition "
            "(its kept steps, with a 0 m/s point beside a rest step under rest anchors) is "
            "timed by where its speed first crosses 10 % and 90 % of its change, in aligned "
            "steps; the means over the training captures, stretched by 1/0.8 to the whole "
            "ramp, give its start and length. Nothing is read from the graph being tested or "
            "from the held-out take beyond v1 and vn.\n"
            "  - `nearest_take`: the training take (an original, not a mirror) whose own "
            "speeds at the first and last compared aligned steps are closest to v1 and vn (a "
            "rest anchor's end does not choose), rescaled affinely through v1 and vn like the "
            "graph: the best single real take as a profile. Where it has no step at an aligned "
            "index its nearest step's speed is held.\n"
            "- **Ratio.** RMSE(graph) / RMSE(baseline) over the same interior steps: below 1 "
            "the graph predicts better. Its interval resamples "
         << unitsName(rep.r)
         << ", not folds or steps, since the takes of one performer (and a take's mirror) are "
            "not independent evidence.\n\n";
}

void writePerTransition(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  md << "## Per transition (interior RMSE, m/s)\n\n"
        "Intervals rest on few "
     << unitsName(r)
     << ": with two or three, a percentile bootstrap can only span the range of their folds' "
        "ratios, so a narrow interval there is no sign of precision. A transition from stand or "
        "to stop has a second row with the rest steps as end steps.\n\n"
        "| transition | counted | "
     << unitsName(r) << " | interior steps |";
  for (Predictor p : kPredictors) md << " " << predictorName(p) << " |";
  md << " strongest baseline | endpoint / strongest |\n|---|---:|---:|---:|";
  for (size_t k = 0; k < std::size(kPredictors); ++k) md << "---:|";
  md << "---|---|\n";
  auto row = [&](const std::string& label, const std::vector<FoldResult>& folds,
                 const FoldSelection& s) {
    std::vector<PooledScore> pooled;
    for (Predictor p : kPredictors) pooled.push_back(poolInterior(folds, p, s));
    if (pooled[0].folds == 0) return;
    double best = INFINITY;
    for (const PooledScore& p : pooled) best = std::min(best, p.rmseMps);
    md << "| " << label << " | " << pooled[0].folds << " | " << pooled[0].units << " | "
       << pooled[0].steps << " |";
    for (size_t k = 0; k < pooled.size(); ++k) {
      // Equal as printed counts as tied: a table must not bold one of two equal numbers.
      const bool isBest = fmt(pooled[k].rmseMps) == fmt(best);
      md << " " << (isBest ? "**" : "") << fmt(pooled[k].rmseMps) << (isBest ? "**" : "") << " |";
    }
    const auto [base, ri] = againstStrongest(folds, rep.options.bootstrap, s);
    md << " " << predictorName(base) << " | " << ratioText(ri) << mark(ri) << " |\n";
  };
  for (const auto& [o, t] : foldTransitions(r)) {
    row(transitionName(o, t), r.folds, only(o, t));
    if (rep.withoutRestAnchors != nullptr && (isRestAction(o) || isRestAction(t))) {
      row(transitionName(o, t) + ", rest steps as end steps", rep.withoutRestAnchors->folds,
          only(o, t));
    }
  }
  for (const Slice& slice : slices(r, rep.withoutRestAnchors)) {
    row("**" + slice.label + "**", *slice.folds, slice.selection);
  }
  md << "\n";
}

void writePerParticipant(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  std::map<std::string, std::set<std::string>> transitions, captures;
  for (const FoldResult& f : r.folds) {
    if (!f.counted()) continue;
    transitions[f.participant].insert(transitionName(f.origin, f.target));
    captures[f.participant].insert(f.take);
  }
  if (transitions.empty()) return;
  const Predictor gaitBase = strongestBaseline(r.folds, restFilter(RestFilter::BetweenGaits));
  const Predictor allBase = strongestBaseline(r.folds);
  md << "## Per participant\n\n"
        "Each participant's counted transitions, scored when that participant was held out. "
        "*Between gaits* against the headline's strongest baseline (`"
     << predictorName(gaitBase)
     << "`), *all* (rest anchors) against the strongest of all "
        "transitions (`"
     << predictorName(allBase)
     << "`). One participant's ratio is a single draw: no interval.\n\n"
        "| participant | captures | transitions | between gaits: steps | endpoint | `"
     << predictorName(gaitBase) << "` | ratio | all: steps | endpoint | `" << predictorName(allBase)
     << "` | ratio |\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [participant, names] : transitions) {
    FoldSelection gait = restFilter(RestFilter::BetweenGaits);
    gait.participant = participant;
    FoldSelection any;
    any.participant = participant;
    const PooledScore ge = poolInterior(r.folds, Predictor::Endpoint, gait);
    const PooledScore gb = poolInterior(r.folds, gaitBase, gait);
    const PooledScore ae = poolInterior(r.folds, Predictor::Endpoint, any);
    const PooledScore ab = poolInterior(r.folds, allBase, any);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    auto cells = [&](const PooledScore& e, const PooledScore& b) {
      if (e.steps == 0) return std::string("0 | - | - | -");
      return std::to_string(e.steps) + " | " + fmt(e.rmseMps) + " | " + fmt(b.rmseMps) + " | " +
             fmt(b.rmseMps > 1e-9 ? e.rmseMps / b.rmseMps : NAN);
    };
    md << "| " << participant << " | " << captures[participant].size() << " | " << list << " | "
       << cells(ge, gb) << " | " << cells(ae, ab) << " |\n";
  }
  md << "\n";
}

void writeCoverage(Report& rep) {
  const EvaluationResult& r = rep.r;
  std::ostringstream& md = rep.md;
  // Participants and captures per transition over every fold (counted or not): what a held-out
  // participant's fold can be trained on is the others.
  std::map<std::string, std::set<std::string>> participants, captures, countedParticipants;
  for (const FoldResult& f : r.folds) {
    const std::string name = transitionName(f.origin, f.target);
    participants[name].insert(f.participant);
    captures[name].insert(f.take);
    if (f.counted()) countedParticipants[name].insert(f.participant);
  }
  md << "## What the corpus can show\n\n"
        "Participants and captures with a take of each transition. A transition performed by "
        "one participant has no graph when that participant is held out: it cannot be "
        "evaluated on people, only described.\n\n"
        "| transition | participants | captures | participants counted |\n"
        "|---|---:|---:|---:|\n";
  for (const auto& [name, who] : participants) {
    md << "| " << name << " | " << who.size() << " | " << captures[name].size() << " | "
       << countedParticipants[name].size() << " |\n";
  }
  md << "\n";
}

void writeTakesToCheck(Report& rep, const AnalysisResult& analysis) {
  std::ostringstream& md = rep.md;
  // The whole data's analysis: which takes' keys sit at an edge, and which were left out.
  std::map<std::string, std::vector<std::string>> leftOut, levelled;  // transition -> lines
  for (const TakeAnalysis& t : analysis.takes) {
    if (t.take.mirrored || t.failed) continue;
    for (const TransitionWindow& w : t.transitions) {
      if (w.empty() || !w.edgeKey.atEdge) continue;
      const std::string line = t.take.id + " (key " + (w.edgeKey.changeMps >= 0 ? "+" : "") +
                               fmt(w.edgeKey.changeMps, 2) + " m/s against the step next to it)";
      (w.leftOut ? leftOut : levelled)[transitionName(w.origin, w.target)].push_back(line);
    }
  }
  md << "## Takes to check\n\n"
        "A key step at a take's first or last step may be where the capture volume, not the "
        "performer, ended the transition. Such a take is aligned on it only if the speed has "
        "levelled off there (the neighbouring step within "
     << fmt(kEdgeKeyLevelMps, 1)
     << " m/s; a step to or from rest is the performer's own end); otherwise it is left out of "
        "its graph, and its fold is not counted.\n\n";
  if (leftOut.empty() && levelled.empty()) {
    md << "No take of this data has its key at an edge.\n\n";
  }
  int graphsLost = 0;
  for (const auto& [name, lines] : leftOut) {
    const size_t at = name.find('>');
    const TransitionGraph* g = analysis.table.findGraph(name.substr(0, at), name.substr(at + 1));
    const bool lost = g == nullptr || g->derived;
    graphsLost += lost ? 1 : 0;
    md << "- **" << name << "**, left out"
       << (lost ? " (every take of it: the graph is now " +
                      std::string(g == nullptr ? "absent" : "derived from " + g->derivedFrom) + ")"
                : "")
       << ":";
    for (const std::string& l : lines) md << " " << l << ";";
    md << "\n";
  }
  for (const auto& [name, lines] : levelled) {
    md << "- " << name << ", key at an edge but levelled off, kept:";
    for (const std::string& l : lines) md << " " << l << ";";
    md << "\n";
  }
  const EvaluationResult* kept = rep.context.edgeKeysKept;
  if (!leftOut.empty()) {
    md << "\nThe rule changes " << leftOut.size() << " measured "
       << (leftOut.size() == 1 ? "graph" : "graphs") << " of the whole data (" << graphsLost
       << " of them no longer measured)";
    if (kept != nullptr && kept->folds.size() == rep.r.folds.size()) {
      int changed = 0, uncounted = 0;
      for (size_t i = 0; i < kept->folds.size(); ++i) {
        const FoldResult& a = rep.r.folds[i];
        const FoldResult& b = kept->folds[i];
        if (a.counted() != b.counted()) ++uncounted;
        const PredictorScore* sa = a.score(Predictor::Endpoint);
        const PredictorScore* sb = b.score(Predictor::Endpoint);
        const bool same = sa != nullptr && sb != nullptr && a.counted() == b.counted() &&
                          (std::isnan(sa->interiorRmseMps) ||
                           std::abs(sa->interiorRmseMps - sb->interiorRmseMps) < 1e-9);
        changed += same ? 0 : 1;
      }
      md << " and " << changed << " of the " << kept->folds.size() << " scored transitions ("
         << uncounted << " counted only with the edge keys kept). With them kept:";
      for (RestFilter rest : {RestFilter::BetweenGaits, RestFilter::Any}) {
        const auto [base, ri] =
            againstStrongest(kept->folds, rep.options.bootstrap, restFilter(rest));
        md << " " << (rest == RestFilter::Any ? "all" : "between gaits") << ", endpoint / "
           << predictorName(base) << " " << ratioText(ri) << " over " << ri.folds << " folds"
           << (rest == RestFilter::Any ? "." : ";");
      }
    } else {
      md << ".";
    }
    md << "\n";
  }
  md << "\n";
}

void writeFoldWins(Report& rep) {
  std::ostringstream& md = rep.md;
  md << "## Fold by fold\n\n"
        "Counted folds where the graph's interior RMSE is lower, higher, or within 0.5 mm/s "
        "of the baseline's:\n\n"
        "| baseline | graph lower | graph higher | tied |\n|---|---:|---:|---:|\n";
  for (Predictor b : {Predictor::Linear, Predictor::LinearTime, Predictor::RampHold,
                      Predictor::NearestTake, Predictor::Literal}) {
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
        "The graph against the two ramps and the strongest baseline again, with the request "
        "left unclamped (the take's own end velocities), and with folds on a derived "
        "(inverted) graph left out; between gaits and over all transitions (rest anchors).\n\n"
        "| folds | counted | endpoint / linear | endpoint / linear_time | endpoint / ramp_hold | "
        "endpoint / nearest_take |\n|---|---:|---|---|---|---|\n";
  for (RestFilter rest : {RestFilter::BetweenGaits, RestFilter::Any}) {
    const std::string where = rest == RestFilter::Any ? "all" : "between gaits";
    FoldSelection base = restFilter(rest);
    FoldSelection unclamped = base;
    unclamped.unclamped = true;
    FoldSelection measured = base;
    measured.measuredOnly = true;
    const std::vector<std::pair<std::string, FoldSelection>> rows = {
        {where + ", as the headline", base},
        {where + ", request unclamped", unclamped},
        {where + ", measured graphs only", measured}};
    for (const auto& [label, s] : rows) {
      md << "| " << label << " | " << poolInterior(rep.r.folds, Predictor::Endpoint, s).folds;
      for (Predictor b : kBaselines) md << " | " << ratioText(rep.ratio(Predictor::Endpoint, b, s));
      md << " |\n";
    }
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
  if (!f.servedBy.empty()) parts.push_back("graph of " + f.servedBy + " (the other rest label)");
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
        "*Fold graph*: captures left in the graph without the held-out group, and its trim "
        "window (steps before / after the key). *Compared*: the take's aligned steps on it. "
        "RMSEs are over the interior steps. *NN*: the aligned window the synthesis' nearest "
        "neighbour would choose for this target velocity (= when it matches the compared "
        "steps).\n\n"
        "*Hold*: the ramp-then-hold's start and length in aligned steps (from the training "
        "takes). *Nearest*: the training take the `nearest_take` baseline rescales.\n\n"
        "| take | participant | transition | fold graph | compared | interior | request v1 -> vn "
        "(m/s) |";
  for (Predictor p : kPredictors) md << " " << predictorName(p) << " |";
  md << " hold | nearest | NN | note |\n|---|---|---|---|---|---:|---|";
  for (size_t k = 0; k < std::size(kPredictors); ++k) md << "---:|";
  md << "---|---|---|---|\n";
  for (const FoldResult& f : rep.r.folds) {
    md << "| " << f.take << " | " << f.participant << " | " << transitionName(f.origin, f.target)
       << " | ";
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
    const std::string hold =
        std::isfinite(f.trainingOnsetAligned)
            ? fmt(f.trainingOnsetAligned, 2) + " + " + fmt(f.trainingDurationSteps, 2)
            : std::string("-");
    md << " " << hold << " | "
       << (f.nearestTrainingTake ? f.nearestTrainingTake->name() : std::string("-")) << " | " << nn
       << " | " << foldNote(f) << " |\n";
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
        "Each fold's request, synthesised from the table without the held-out group with the "
        "endpoint, "
        "literal and linear profiles and the synthesis' own step count. Per transition and "
        "profile: achieved velocity against the real take on the aligned steps both have; "
        "foot skating per contact after the IK foot lock and before it; the largest joint "
        "angular-velocity jump at a seam against the largest inside the clips (means over "
        "motions with a seam; *rough seams* counts those whose seam jump exceeds their "
        "interior jump); the deepest ground penetration; time per synthesis. Per-fold values "
        "are in the JSON.\n\n"
        "| transition | profile | motions | with seams | achieved vs real (m/s) | skating mean "
        "(cm/contact) | largest slide (cm) | before the foot lock (cm) | seam jump (rad/s) | "
        "interior jump (rad/s) | rough seams | deepest penetration (cm) |"
     << (rep.context.reproducible ? "" : " ms |")
     << "\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
     << (rep.context.reproducible ? "" : "---:|") << "\n";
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
       << s.roughSeams << " | " << fmt(s.maxPenetrationCm, 2) << " |";
    if (!rep.context.reproducible) md << " " << fmt(s.milliseconds / n, 1) << " |";
    md << "\n";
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
        "are normal."
     << (rep.context.reproducible ? ""
                                  : " Times include the first loads of clip sources, which later "
                                    "syntheses find cached.")
     << "\n";
  if (!failures.empty()) {
    md << "\n### Synthesis failures\n\n";
    for (const auto& line : failures) md << "- " << line << "\n";
  }
  md << "\n";
}

void writeJsonFields(Report& rep) {
  rep.md
      << "## JSON output (`--json`, schema `" << kSchema
      << "`)\n\n"
         "- `schema`; `annotations`: null, or what the annotations did {`file`, `sha256`, "
         "`excluded_takes`, `contact_edits`, `edited_steps`, `label_overrides`, "
         "`excluded_captures` (left out of the folds)}; `design`: `folds` (`participant`, "
         "`capture` or `test_set`), `score` (`interior_rmse`), `clamp` (`step_class`), "
         "`bootstrap` {`unit`: `participant` or `capture`, `resamples`, `seed`, `level`}; "
         "`predictors`: names in column order.\n"
         "- `headline`: per predictor {`rmse_mps`, `steps`, `folds`, `captures`, `units`} "
         "pooled over all counted folds' interior steps (rest anchors); `ratios`: "
         "[{`numerator`, `denominator`, `ratio`, `low`, `high`, `captures`, `units`, `folds`, "
         "`steps`}] for endpoint against each baseline, literal/linear and "
         "linear_time/linear; `strongest_baseline`; `between_gaits` and `rest_transitions`: "
         "{`headline`, `ratios`, `strongest_baseline`} over those transitions; "
         "`per_transition`: the same per transition {`origin`, `target`, `headline`, "
         "`ratios`}.\n"
         "- `folds[]`: `take` (the held-out capture), `participant`, `held_out` (its fold's "
         "group), `unit` (its bootstrap unit), `origin`, `target`, "
         "`window` (index of the take's transition), `counted`, `graph_available`, "
         "`derived_graph`, `graph_served_by` (the pair under the other rest label whose measured "
         "graph served it, or empty), `graph_captures` (captures in the fold graph, never the "
         "held-out "
         "one), `graph_clips`, `graph_steps_before` / `graph_steps_after` (its trim window), "
         "`window_steps`, `key_step_index`, `key_at_edge`, `key_edge_change_mps` and "
         "`key_left_out` (a take to check, not counted), `trimmed_steps`, `uncovered_steps`, "
         "`aligned_steps` (the compared steps), `real_mps`, `step_classes`, `graph_mean_mps`, "
         "`graph_mean_duration_s`, `graph_captures_per_step` (all per compared step), "
         "`interior_steps`, `v_from_mps` / "
         "`v_to_mps` (real), `request_from` / `request_to` {`mps`, `class`, `clamped`, "
         "`unchecked`, `min_mps`, `max_mps`}, `nearest_neighbour` {`first_aligned`, "
         "`last_aligned`, `take`}, `training` {`ramp_start_aligned`, `ramp_length_steps`, "
         "`timed_captures`, `nearest_take`, `nearest_take_mps`} (the baselines' training "
         "statistics), `predictors[]` {`name`, `predicted_mps`, "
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
                                       {"captures", pooled.captures},
                                       {"units", pooled.units}};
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
                           {"units", ri.units},
                           {"folds", ri.folds},
                           {"steps", ri.steps}});
  }
  j["strongest_baseline"] = predictorName(strongestBaseline(r.folds, s));
  return j;
}

Json foldJson(const FoldResult& f) {
  Json j;
  j["take"] = f.take;
  j["participant"] = f.participant;
  j["held_out"] = f.heldOut;
  j["unit"] = f.unit;
  j["origin"] = f.origin;
  j["target"] = f.target;
  j["window"] = f.window;
  j["counted"] = f.counted();
  j["graph_available"] = f.graphAvailable;
  j["derived_graph"] = f.derivedGraph;
  j["graph_served_by"] = f.servedBy;
  j["graph_captures"] = f.graphCaptures;
  j["graph_clips"] = f.graphClips;
  j["graph_steps_before"] = f.graphStepsBefore;
  j["graph_steps_after"] = f.graphStepsAfter;
  j["window_steps"] = f.windowSteps;
  j["key_step_index"] = f.keyStepIndex;
  j["key_at_edge"] = f.edgeKey.atEdge;
  j["key_edge_change_mps"] = num(f.edgeKey.atEdge ? f.edgeKey.changeMps : NAN);
  j["key_left_out"] = f.keyLeftOut;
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
  j["training"] = {
      {"ramp_start_aligned", num(f.trainingOnsetAligned)},
      {"ramp_length_steps", num(f.trainingDurationSteps)},
      {"timed_captures", f.trainingTimedCaptures},
      {"nearest_take", f.nearestTrainingTake ? f.nearestTrainingTake->name() : std::string()},
      {"nearest_take_mps", numbers(f.nearestTrainingMps)}};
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
  j["design"] = {
      {"folds", r.testSet ? std::string("test_set") : foldUnitName(r.foldUnit)},
      {"score", "interior_rmse"},
      {"clamp", "step_class"},
      {"bootstrap",
       {{"unit", r.foldUnit == FoldUnit::Capture && !r.testSet ? "capture" : "participant"},
        {"resamples", options.bootstrap.resamples},
        {"seed", options.bootstrap.seed},
        {"level", options.bootstrap.level}}}};
  j["predictors"] = Json::array();
  for (Predictor p : kPredictors) j["predictors"].push_back(predictorName(p));
  const Json all = summaryJson(r, options, {});
  j["headline"] = all["headline"];
  j["ratios"] = all["ratios"];
  j["strongest_baseline"] = all["strongest_baseline"];
  j["between_gaits"] = summaryJson(r, options, restFilter(RestFilter::BetweenGaits));
  j["rest_transitions"] = summaryJson(r, options, restFilter(RestFilter::RestOnly));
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
  writePerParticipant(rep);
  writeCoverage(rep);
  writeTakesToCheck(rep, analysis);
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
  out << "counted " << counted << " of " << result.folds.size() << " scored transitions ("
      << result.heldOutCaptures << " captures, "
      << (result.testSet ? std::string("one test set")
                         : std::to_string(result.heldOutGroups) + " " +
                               foldUnitName(result.foldUnit) + " folds")
      << ") in " << fmt(seconds, 1) << " s; wrote " << wrote << "\n";
  for (RestFilter rest : {RestFilter::BetweenGaits, RestFilter::RestOnly, RestFilter::Any}) {
    const FoldSelection s = restFilter(rest);
    const char* label = rest == RestFilter::BetweenGaits ? "between gaits (headline)"
                        : rest == RestFilter::RestOnly   ? "from or to rest"
                                                         : "all";
    const auto [base, ri] = againstStrongest(result.folds, options.bootstrap, s);
    if (ri.folds == 0) {
      out << "  " << label << ": no counted fold\n";
      continue;
    }
    out << "  " << label << ": endpoint "
        << fmt(poolInterior(result.folds, Predictor::Endpoint, s).rmseMps)
        << " m/s, strongest baseline " << predictorName(base) << " "
        << fmt(poolInterior(result.folds, base, s).rmseMps) << " m/s over " << ri.steps
        << " interior steps; endpoint / " << predictorName(base) << ": " << ratioText(ri) << " ("
        << verdict(ri) << ")\n";
  }
  return out.str();
}

}  // namespace stepgraph::io
