// stepgraph evaluate: leave-one-out evaluation of the synthesis against the real transition
// takes of a dataset (issue 4), written as a Markdown report (docs/evaluation.md):
//   stepgraph evaluate ../shared/mocap/MANIFEST.tsv --out docs/evaluation.md [--json F]
// Exit codes: 0 when at least one take was evaluated, 1 when none could be, 2 usage error.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "Commands.h"
#include "stepgraph/analytics/SynthesisEvaluation.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ClipLoader.h"
#include "stepgraph/io/Dataset.h"

namespace stepgraph::cli {

namespace {

struct EvaluateArgs {
  std::string dataset, out, json;
  bool noMotion = false;
  std::string command;  // as typed, for the report
};

std::string fmt(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

// Which pooled scores are the lowest: equal to 0.5 mm/s (the printed precision) count as tied,
// so a tie is shown as one rather than won by the first column.
std::vector<bool> lowest(const std::vector<PooledScore>& pooled) {
  double min = INFINITY;
  for (const PooledScore& p : pooled) {
    if (p.folds > 0 && std::isfinite(p.rmseMps)) min = std::min(min, p.rmseMps);
  }
  std::vector<bool> out;
  for (const PooledScore& p : pooled) {
    out.push_back(p.folds > 0 && std::isfinite(p.rmseMps) && p.rmseMps <= min + 5e-4);
  }
  return out;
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

std::string markdown(const EvaluationResult& r, const EvaluationOptions& options,
                     const EvaluateArgs& args, const io::DatasetLoad& dataset, double seconds) {
  std::ostringstream md;
  const auto& profiles = options.profiles;
  md << "# Evaluation: synthesised transitions against real ones (leave-one-out)\n\n";
  md << "Reproduce (from the repository root, after building):\n\n```\n"
     << args.command << "\n```\n\n";
  md << "Generated " << utcNow() << " by stepgraph " << STEPGRAPH_VERSION << " in "
     << fmt(seconds, 1) << " s: " << dataset.takes.size() << " takes loaded ("
     << dataset.failures.size() << " failed), " << r.analysedTakes
     << " analysed with their mirrored copies, " << r.folds.size()
     << " held-out (take, transition) folds.\n\n";
  md << "## What is measured\n\n"
        "For every real take that contributes to a measured transition graph, the whole analysis "
        "is re-run without that take and its mirrored copy (so its graph, bounds and step clips "
        "are gone), and the same transition is synthesised with the take's own first and last "
        "kept-step velocities. The synthesised per-step velocity profile is compared with the "
        "take's real per-step velocities on the aligned steps both have (the key step is 0), as "
        "an RMSE in m/s. The step count is the synthesis' own choice (nearest neighbour), so it "
        "can differ from the real take's; only common aligned steps are compared. Velocities "
        "outside the remaining takes' bounds are clamped (marked *clamped*).\n\n"
        "- **endpoint**: v(s) = v1 + lambda' (v_mean(s) - v_mean(1)), meets both endpoints.\n"
        "- **literal**: the paper's equation (1), v(s) = lambda v_mean(s), "
        "lambda = |v1 - vn| / |v1_mean - vn_mean|.\n"
        "- **linear**: the straight ramp from v1 to vn (the baseline the paper rejects).\n\n"
        "Because endpoint and linear both meet the first and last velocity exactly, their "
        "difference lies entirely in the interior steps; a transition of two or three kept steps "
        "leaves them little or nothing to differ on.\n\n";

  // Per transition.
  std::set<std::pair<std::string, std::string>> pairs;
  for (const FoldResult& f : r.folds) pairs.insert({f.origin, f.target});
  md << "## Per-step velocity RMSE per transition (m/s, pooled over steps)\n\n";
  md << "| transition | folds | steps |";
  for (ProfileKind k : profiles) md << " " << profileKindName(k) << " |";
  md << " best |\n|---|---:|---:|";
  for (size_t k = 0; k < profiles.size(); ++k) md << "---:|";
  md << "---|\n";
  // One table row of pooled scores: the lowest in bold, ties named together.
  auto pooledRow = [&](const std::string& label, const std::vector<PooledScore>& pooled) {
    md << "| " << label << " | " << pooled[0].folds << " | " << pooled[0].steps << " |";
    const std::vector<bool> best = lowest(pooled);
    std::string bestNames;
    for (size_t k = 0; k < pooled.size(); ++k) {
      md << " " << (best[k] ? "**" : "") << fmt(pooled[k].rmseMps) << (best[k] ? "**" : "") << " |";
      if (best[k])
        bestNames += (bestNames.empty() ? "" : " = ") + std::string(profileKindName(profiles[k]));
    }
    md << " " << bestNames << " |\n";
  };
  auto row = [&](const std::string& label, const std::string& o, const std::string& t) {
    std::vector<PooledScore> pooled;
    for (size_t k = 0; k < profiles.size(); ++k) pooled.push_back(poolScores(r.folds, k, o, t));
    if (pooled.empty() || pooled[0].folds == 0) {
      md << "| " << label << " | 0 | 0 |";
      for (size_t k = 0; k < profiles.size(); ++k) md << " n/a |";
      md << " |\n";
      return;
    }
    pooledRow(label, pooled);
  };
  for (const auto& [o, t] : pairs) row(o + ">" + t, o, t);
  row("**all**", "", "");
  md << "\nFolds won (lowest RMSE, ties count for each):";
  for (size_t k = 0; k < profiles.size(); ++k) {
    const PooledScore p = poolScores(r.folds, k);
    md << " " << profileKindName(profiles[k]) << " " << p.wins << "/" << p.folds << ";";
  }
  md << "\n\n";

  // The shape alone, without the evaluation's clamping and step-count choice.
  md << "## The profile's shape alone (m/s, pooled over steps)\n\n"
        "The same folds, with each profile computed directly on the held-out take's own kept "
        "aligned steps (those the graph without it covers), from the take's own, unclamped, "
        "first and last velocity there: no action bounds and no nearest-neighbour step count "
        "stand between the profile and the take. Only folds with at least 3 such steps count "
        "(with one or two, endpoint and linear both meet every step by construction). This is "
        "the fairest test of what the mean graph's shape predicts about an unseen take.\n\n";
  md << "| transition | folds | steps |";
  for (ProfileKind k : profiles) md << " " << profileKindName(k) << " |";
  md << " best |\n|---|---:|---:|";
  for (size_t k = 0; k < profiles.size(); ++k) md << "---:|";
  md << "---|\n";
  auto shapeRow = [&](const std::string& label, const std::string& o, const std::string& t) {
    std::vector<PooledScore> pooled;
    for (size_t k = 0; k < profiles.size(); ++k) {
      pooled.push_back(poolShapeScores(r.folds, k, o, t));
    }
    if (pooled.empty() || pooled[0].folds == 0) return;
    pooledRow(label, pooled);
  };
  for (const auto& [o, t] : pairs) shapeRow(o + ">" + t, o, t);
  shapeRow("**all**", "", "");
  md << "\n";

  // Per fold.
  md << "## Per take\n\n| take | transition | real steps | synth steps | v_from -> v_to (m/s) |";
  for (ProfileKind k : profiles) md << " " << profileKindName(k) << " |";
  md << " note |\n|---|---|---:|---:|---|";
  for (size_t k = 0; k < profiles.size(); ++k) md << "---:|";
  md << "---|\n";
  for (const FoldResult& f : r.folds) {
    const int synthSteps = f.scores.empty() ? 0 : f.scores[0].syntheticSteps;
    md << "| " << f.take << " | " << f.origin << ">" << f.target << " | " << f.realSteps << " | "
       << (f.scores.empty() ? "-" : std::to_string(synthSteps)) << " | " << fmt(f.vFromMps, 2)
       << " -> " << fmt(f.vToMps, 2) << " |";
    for (size_t k = 0; k < profiles.size(); ++k) {
      md << " " << (k < f.scores.size() && f.scores[k].planned ? fmt(f.scores[k].rmseMps) : "-")
         << " |";
    }
    std::string note = f.note;
    if (f.derivedGraph) note += (note.empty() ? "" : "; ") + std::string("derived graph");
    if (f.clamped) note += (note.empty() ? "" : "; ") + std::string("clamped");
    if (!f.scores.empty() && !f.scores[0].error.empty()) {
      note += (note.empty() ? "" : "; ") + f.scores[0].error;
    }
    md << " " << note << " |\n";
  }

  // Reading the numbers: facts about the folds that decide how far the RMSEs can be read.
  {
    int single = 0, clampedFolds = 0, noGraph = 0, derived = 0;
    std::set<std::string> missing;
    for (const FoldResult& f : r.folds) {
      if (!f.graphAvailable) {
        ++noGraph;
        missing.insert(f.origin + ">" + f.target);
        continue;
      }
      if (f.realSteps == 1) ++single;
      if (f.clamped) ++clampedFolds;
      if (f.derivedGraph) ++derived;
    }
    double worstLiteral = 0.0;
    std::string worstLiteralFold;
    for (size_t k = 0; k < profiles.size(); ++k) {
      if (profiles[k] != ProfileKind::Literal) continue;
      for (const FoldResult& f : r.folds) {
        if (k < f.scores.size() && f.scores[k].planned && f.scores[k].rmseMps > worstLiteral) {
          worstLiteral = f.scores[k].rmseMps;
          worstLiteralFold = f.take + " (" + f.origin + ">" + f.target + ")";
        }
      }
    }
    md << "## Reading the numbers\n\n";
    md << "- " << noGraph << " fold(s) cannot be evaluated: the held-out take was the only capture "
       << "of its transition, so the table without it has no graph";
    if (!missing.empty()) {
      md << " (";
      bool first = true;
      for (const auto& m : missing) {
        md << (first ? "" : ", ") << m;
        first = false;
      }
      md << ")";
    }
    md << ".";
    if (missing.count("walk>run")) {
      md << " The method's showcase walk>run is among them: one take records it.";
    }
    md << "\n";
    md << "- " << single << " fold(s) keep a single real step (the transition's trimmed window "
       << "is the key step alone): one step is compared, whose velocity is both the take's v1 "
       << "and vn, so these folds say little about a profile's shape; where the synthesis "
       << "also plans a single step, endpoint and linear ask for the same velocity and differ "
       << "from the take only by the clamping.\n";
    md << "- " << clampedFolds << " fold(s) had to clamp v1 or vn into the bounds of the "
       << "remaining takes (the held-out take's own velocities lie outside the other takes' "
       << "5th-95th percentile range for the action).\n";
    if (derived) md << "- " << derived << " fold(s) used a derived (inverted) graph.\n";
    if (!worstLiteralFold.empty()) {
      md << "- literal's largest RMSE, " << fmt(worstLiteral) << " m/s on " << worstLiteralFold
         << ", comes from equation (1) itself: it scales the whole graph by lambda = |v1 - vn| "
            "/ |v1_mean - vn_mean|, which is large where the graph's ends lie close together, "
            "and it cannot meet both requested velocities (docs/method.md, Synthesis).\n";
    }
    md << "\n";
  }

  // Where the ramp wins.
  md << "\n## Where the graph loses to the ramp\n\n";
  size_t endpointIndex = profiles.size(), linearIndex = profiles.size();
  for (size_t k = 0; k < profiles.size(); ++k) {
    if (profiles[k] == ProfileKind::Endpoint) endpointIndex = k;
    if (profiles[k] == ProfileKind::Linear) linearIndex = k;
  }
  int losses = 0, compared = 0, ties = 0;
  std::ostringstream lossRows;
  if (endpointIndex < profiles.size() && linearIndex < profiles.size()) {
    for (const FoldResult& f : r.folds) {
      if (f.scores.size() <= std::max(endpointIndex, linearIndex)) continue;
      const ProfileScore& e = f.scores[endpointIndex];
      const ProfileScore& l = f.scores[linearIndex];
      if (!e.planned || !l.planned || !std::isfinite(e.rmseMps) || !std::isfinite(l.rmseMps))
        continue;
      ++compared;
      if (std::abs(e.rmseMps - l.rmseMps) < 1e-9) {
        ++ties;
      } else if (l.rmseMps < e.rmseMps) {
        ++losses;
        lossRows << "- " << f.take << " (" << f.origin << ">" << f.target << "): endpoint "
                 << fmt(e.rmseMps) << " vs linear " << fmt(l.rmseMps) << " m/s over " << f.realSteps
                 << " real / " << e.syntheticSteps << " synthesised steps\n";
      }
    }
  }
  md << "The endpoint profile is worse than the ramp on " << losses << " of " << compared
     << " folds (" << ties
     << " ties, where the transition has no interior step both "
        "profiles could differ on):\n\n"
     << (losses ? lossRows.str() : std::string("- none\n")) << "\n";

  // Motion quality.
  if (options.synthesiseMotion) {
    md << "## Motion quality of the synthesised transitions\n\n"
          "Per fold and profile: achieved velocity (measured on the final motion) against the "
          "real take, and against the profile's wanted velocity; foot skating per contact after "
          "the IK foot lock (and before it, in brackets); the largest joint angular-velocity "
          "jump at a seam against the largest inside the clips; the deepest ground penetration "
          "of an ankle or toe joint; synthesis time.\n\n"
          "| take | transition | profile | achieved vs real (m/s) | achieved vs wanted (m/s) | "
          "skating mean / max cm (before IK) | seam / interior jump (rad/s) | penetration (cm) | "
          "ms |\n|---|---|---|---:|---:|---|---|---:|---:|\n";
    // Sums per (transition, profile) and per profile; seam jumps only over motions that have
    // a seam (one-step motions have none, and averaging in their 0 would flatter the seams).
    struct Sum {
      double skate = 0, maxSkate = 0, before = 0, seam = 0, interior = 0, maxPen = 0, ms = 0;
      int n = 0, withSeams = 0, roughSeams = 0;
      void add(const ProfileScore& s) {
        skate += s.skatingMeanCm;
        maxSkate = std::max(maxSkate, s.skatingMaxCm);
        before += s.skatingBeforeIkMeanCm;
        maxPen = std::max(maxPen, s.penetrationMaxCm);
        ms += s.milliseconds;
        ++n;
        if (s.syntheticSteps >= 2) {
          seam += s.seamJumpRadPs;
          interior += s.interiorJumpRadPs;
          ++withSeams;
          if (s.seamJumpRadPs > s.interiorJumpRadPs) ++roughSeams;
        }
      }
    };
    std::map<ProfileKind, Sum> sums;
    std::map<std::pair<std::string, ProfileKind>, Sum> byTransition;
    for (const FoldResult& f : r.folds) {
      for (const ProfileScore& s : f.scores) {
        if (!s.synthesised) continue;
        md << "| " << f.take << " | " << f.origin << ">" << f.target << " | "
           << profileKindName(s.kind) << " | " << fmt(s.achievedRmseMps) << " | "
           << fmt(s.velocityErrorRmseMps) << " | " << fmt(s.skatingMeanCm, 2) << " / "
           << fmt(s.skatingMaxCm, 2) << " (" << fmt(s.skatingBeforeIkMeanCm, 1) << ") | "
           << (s.syntheticSteps >= 2 ? fmt(s.seamJumpRadPs, 1) : std::string("no seam")) << " / "
           << fmt(s.interiorJumpRadPs, 1) << " | " << fmt(s.penetrationMaxCm, 2) << " | "
           << fmt(s.milliseconds, 1) << " |\n";
        sums[s.kind].add(s);
        byTransition[{f.origin + ">" + f.target, s.kind}].add(s);
      }
    }
    md << "\n### Summary per transition and profile\n\n"
          "Seam and interior jumps are means over the motions with at least one seam; *rough "
          "seams* counts those whose largest seam jump exceeds the largest jump inside their "
          "clips.\n\n| transition | profile | motions | with seams | skating mean (cm/contact) | "
          "largest contact slide (cm) | mean before the foot lock (cm) | seam jump (rad/s) | "
          "interior jump (rad/s) | rough seams | deepest penetration (cm) | ms per synthesis "
          "|\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    auto summaryRow = [&](const std::string& label, ProfileKind k, const Sum& sum) {
      const double n = sum.n;
      const double seams = sum.withSeams;
      md << "| " << label << " | " << profileKindName(k) << " | " << sum.n << " | " << sum.withSeams
         << " | " << fmt(sum.skate / n, 2) << " | " << fmt(sum.maxSkate, 2) << " | "
         << fmt(sum.before / n, 1) << " | "
         << (sum.withSeams ? fmt(sum.seam / seams, 1) : std::string("n/a")) << " | "
         << (sum.withSeams ? fmt(sum.interior / seams, 1) : std::string("n/a")) << " | "
         << sum.roughSeams << " | " << fmt(sum.maxPen, 2) << " | " << fmt(sum.ms / n, 1) << " |\n";
    };
    for (const auto& [pair, sum] : byTransition) {
      if (sum.n > 0) summaryRow(pair.first, pair.second, sum);
    }
    for (ProfileKind k : profiles) {
      const auto it = sums.find(k);
      if (it != sums.end() && it->second.n > 0) summaryRow("**all**", k, it->second);
    }
    md << "\nTimes include the first loads of clip sources (resampling, mirroring, contact "
          "detection), which later syntheses find cached; bench/bench_synth times a synthesis "
          "from a loaded table.\n\n"
          "Skating is measured on the contact intervals of the source clips' own contact "
          "detector, carried through the blend. By the same measure the raw captures slide "
          "several centimetres per contact (heel strike and toe-off frames at the ends of the "
          "detector's intervals), which is why the unlocked values are not near zero even for "
          "real motion. Where the lock leaves a slide, the leg could not reach the locked "
          "position (the synthesis warns and counts those frames). Penetration is relative to "
          "the detector's floor, the planted height of the lowest foot joint, so a few "
          "millimetres below it are normal.\n";
    std::set<std::string> failures;
    for (const FoldResult& f : r.folds) {
      for (const ProfileScore& s : f.scores) {
        if (!s.error.empty())
          failures.insert(f.take + " (" + f.origin + ">" + f.target + ", " +
                          profileKindName(s.kind) + "): " + s.error);
      }
    }
    if (!failures.empty()) {
      md << "\n### Synthesis failures\n\n";
      for (const auto& line : failures) md << "- " << line << "\n";
    }
  }
  if (!dataset.failures.empty()) {
    md << "\n## Takes that did not load\n\n";
    for (const auto& f : dataset.failures) md << "- " << f.text() << "\n";
  }
  return md.str();
}

nlohmann::ordered_json toJson(const EvaluationResult& r) {
  nlohmann::ordered_json j;
  j["schema"] = "stepgraph.evaluation/1";
  j["folds"] = nlohmann::ordered_json::array();
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  for (const FoldResult& f : r.folds) {
    nlohmann::ordered_json fold;
    fold["take"] = f.take;
    fold["origin"] = f.origin;
    fold["target"] = f.target;
    fold["graph_available"] = f.graphAvailable;
    fold["derived_graph"] = f.derivedGraph;
    fold["clamped"] = f.clamped;
    fold["real_steps"] = f.realSteps;
    fold["v_from_mps"] = num(f.vFromMps);
    fold["v_to_mps"] = num(f.vToMps);
    fold["aligned_steps"] = f.alignedSteps;
    fold["real_mps"] = f.realMps;
    fold["note"] = f.note;
    fold["scores"] = nlohmann::ordered_json::array();
    for (const ProfileScore& s : f.scores) {
      nlohmann::ordered_json score;
      score["profile"] = profileKindName(s.kind);
      score["planned"] = s.planned;
      score["wanted_mps"] = nlohmann::ordered_json::array();
      for (double v : s.wantedMps) score["wanted_mps"].push_back(num(v));
      score["rmse_mps"] = num(s.rmseMps);
      score["first_step_error_mps"] = num(s.firstErrorMps);
      score["last_step_error_mps"] = num(s.lastErrorMps);
      score["shape_rmse_mps"] = num(s.shapeRmseMps);
      score["shape_steps"] = s.shapeSteps;
      score["synthetic_steps"] = s.syntheticSteps;
      score["synthesised"] = s.synthesised;
      score["achieved_rmse_mps"] = num(s.achievedRmseMps);
      score["achieved_vs_wanted_rmse_mps"] = num(s.velocityErrorRmseMps);
      score["skating_before_ik_mean_cm"] = num(s.skatingBeforeIkMeanCm);
      score["milliseconds"] = num(s.milliseconds);
      score["skating_mean_cm"] = num(s.skatingMeanCm);
      score["skating_max_cm"] = num(s.skatingMaxCm);
      score["seam_jump_radps"] = num(s.seamJumpRadPs);
      score["interior_jump_radps"] = num(s.interiorJumpRadPs);
      score["penetration_max_cm"] = num(s.penetrationMaxCm);
      score["error"] = s.error;
      fold["scores"].push_back(score);
    }
    j["folds"].push_back(fold);
  }
  return j;
}

int runEvaluate(const EvaluateArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  io::DatasetLoad dataset;
  try {
    dataset = io::loadDataset(args.dataset);
  } catch (const std::exception& e) {
    std::cerr << "stepgraph evaluate: " << e.what() << "\n";
    return 1;
  }
  for (const auto& f : dataset.failures) std::cerr << "warning: " << f.text() << "\n";
  EvaluationOptions options;
  options.synthesiseMotion = !args.noMotion;
  const bool tty = ::isatty(2);
  options.progress = [tty](int done, int total) {
    if (tty)
      std::cerr << "\revaluating: " << done << "/" << total << " held-out takes" << std::flush;
  };
  io::DatasetClipProvider clips(dataset.takes, options.analysis);
  EvaluationResult result;
  try {
    result = evaluateLeaveOneOut(dataset.takes, clips, options);
  } catch (const std::exception& e) {
    std::cerr << "\nstepgraph evaluate: " << e.what() << "\n";
    return 1;
  }
  if (tty) std::cerr << "\n";
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int evaluated = 0;
  for (const FoldResult& f : result.folds) {
    if (!f.scores.empty() && f.scores[0].planned) ++evaluated;
  }
  try {
    const std::string kept = handWrittenPart(args.out);
    io::writeFileAtomic(args.out,
                        markdown(result, options, args, dataset, seconds) + "\n" +
                            (kept.empty() ? std::string(kHandWrittenMarker) + "\n" : kept));
    if (!args.json.empty()) io::writeFileAtomic(args.json, toJson(result).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "stepgraph evaluate: " << e.what() << "\n";
    return 1;
  }
  std::cout << "evaluated " << evaluated << " of " << result.folds.size()
            << " held-out transitions in " << fmt(seconds, 1) << " s; wrote " << args.out
            << (args.json.empty() ? "" : " and " + args.json) << "\n";
  for (size_t k = 0; k < options.profiles.size(); ++k) {
    const PooledScore p = poolScores(result.folds, k);
    std::cout << "  " << profileKindName(options.profiles[k]) << ": RMSE " << fmt(p.rmseMps)
              << " m/s over " << p.steps << " steps, best on " << p.wins << "/" << p.folds
              << " folds\n";
  }
  return evaluated > 0 ? 0 : 1;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* cmd = app.add_subcommand(
      "evaluate",
      "Leave-one-out evaluation of the synthesis against the real transition takes of a "
      "dataset (Markdown report)");
  cmd->add_option("dataset", args->dataset, "Manifest (.tsv) or folder of takes")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out", args->out, "Markdown report to write (e.g. docs/evaluation.md)")
      ->required();
  cmd->add_option("--json", args->json, "Also write the per-fold numbers as JSON");
  cmd->add_flag("--no-motion", args->noMotion,
                "Compare velocity profiles only (skip motion synthesis and its metrics)");
  cmd->callback([args, &exitCode] {
    args->command = "./build/cli/stepgraph evaluate " + args->dataset + " --out " + args->out +
                    (args->json.empty() ? "" : " --json " + args->json) +
                    (args->noMotion ? " --no-motion" : "");
    exitCode = runEvaluate(*args);
  });
}

}  // namespace stepgraph::cli
