// report.md (AnalysisOutputs.h): what an analyst validating captures reads first.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <future>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "stepgraph/analytics/AnnotationsEffect.h"
#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/GaitAnalysis.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/GaitCsv.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/SafeText.h"

#include "GaitReport.h"
#include "LabEventsReport.h"

namespace stepgraph::io {

namespace {

// Markdown table cells must not break the table.
// Text from files (take names, participants, joint names in warnings, reasons) as Markdown
// text: every character Markdown or HTML would act on is escaped, so a name such as
// "<img src=x onerror=...>.bvh" or "*x*|y" is shown as written, never run or formatted, and a
// table cell stays one cell; control bytes are made visible and tokens cut at 200 bytes
// (printable).
std::string text(std::string_view raw) {
  const std::string s = printable(raw);
  std::string out;
  out.reserve(s.size() + 16);
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    // Inside a word ("16_15.amc") an underscore emphasises nothing: left as written.
    if (c == '_' && i > 0 && i + 1 < s.size() && word(s[i - 1]) && word(s[i + 1])) {
      out += c;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':  // no tag can start without it ('>' alone is text: run>stop stays as written)
        out += "&lt;";
        break;
      case '\n':
      case '\r':
        out += ' ';
        break;
      case '\\':
      case '`':
      case '*':
      case '_':
      case '[':
      case ']':
      case '|':
      case '~':
        out += '\\';
        out += c;
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Text from files inside a code span (`...`), where Markdown and HTML are shown as written:
// only the span's end (a backtick) and line ends must not occur.
std::string code(std::string_view raw) {
  std::string s = printable(raw);
  for (char& c : s) {
    if (c == '`') c = '\'';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// The fraction of steps whose end strike is by the other foot, over the steps between strikes:
// a rest step's foot is the stance foot (from rest) or has no strike at its end (to rest).
double alternationRatio(const std::vector<Step>& steps) {
  int counted = 0, alternating = 0;
  for (const Step& s : steps) {
    if (s.isRest()) continue;
    ++counted;
    alternating += s.endFoot != s.foot;
  }
  return counted == 0 ? 1.0 : static_cast<double>(alternating) / static_cast<double>(counted);
}

std::string classHistogram(const std::vector<Step>& steps) {
  std::map<std::string, int> counts;
  for (const Step& s : steps) ++counts[actionClassName(s.actionClass)];
  std::string out;
  for (const auto& kv : counts) {
    if (!out.empty()) out += ", ";
    out += kv.first + " " + std::to_string(kv.second);
  }
  return out.empty() ? "none" : out;
}

std::string joinLabels(const std::vector<std::string>& labels) {
  std::string out;
  for (const std::string& l : labels) out += (out.empty() ? "" : ">") + l;
  return out;
}

// Why an analyst should look at a take again (empty when nothing stands out).
std::vector<std::string> concerns(const TakeAnalysis& t) {
  std::vector<std::string> out;
  if (t.failed) out.push_back("not analysed: " + t.error);
  int major = 0;
  for (const PhaseDisagreement& d : t.disagreements) major += d.major;
  if (major > 0) {
    out.push_back(std::to_string(major) + " step" + (major == 1 ? "" : "s") +
                  " strongly disagree with the labels");
  }
  // Anomalies in frames that were skipped on load are handled; the others are not.
  int open = 0;
  for (const Anomaly& a : t.anomalies) open += !t.anomalySkipped(a);
  if (open > 0) {
    out.push_back(std::to_string(open) + " load anomal" + (open == 1 ? "y" : "ies") +
                  " inside the analysed frames");
  }
  if (!t.failed && t.steps.steps.empty()) out.push_back("no steps detected");
  if (!t.failed && t.steps.steps.size() >= 4 && alternationRatio(t.steps.steps) < 0.75) {
    out.push_back("feet alternate on only " +
                  fixedText(100.0 * alternationRatio(t.steps.steps), 0) + "% of steps");
  }
  for (const TransitionWindow& w : t.transitions) {
    if (w.empty()) {
      out.push_back("transition " + w.origin + ">" + w.target + " not measured (" + w.notMeasured +
                    ")");
    } else if (w.leftOut) {
      // analysis.edge_keys = "check" (docs/method.md, "Keys at a take's edge").
      out.push_back("transition " + w.origin + ">" + w.target +
                    " left out of its graph: its key is the take's first or last step, the "
                    "speed still changing (" +
                    (w.edgeKey.changeMps > 0 ? "+" : "") + fixedText(w.edgeKey.changeMps, 2) +
                    " m/s against the step next to it)");
    }
  }
  return out;
}

std::string restName(const Step& s) {
  return s.fromRest ? "from rest" : s.toRest ? "to rest" : "";
}

// A step as the annotations section names it: index, file frames, speed and class.
std::string stepText(const Step& s, const SourceFrames& frames) {
  return std::to_string(s.index) + " (file frames " + std::to_string(frames.toFile(s.startFrame)) +
         "-" + std::to_string(frames.toFile(s.endFrame)) + ", " + fixedText(s.speedMps, 2) +
         " m/s " + actionClassName(s.actionClass) + ")";
}

std::string stepList(const std::vector<Step>& steps, const SourceFrames& frames) {
  std::string out;
  for (const Step& s : steps) out += (out.empty() ? "" : "; ") + stepText(s, frames);
  return out.empty() ? "none" : out;
}

std::string editText(const ContactEdit& e) {
  return e.kind == ContactEdit::Kind::Set
             ? "set on " + std::to_string(e.onFrame) + " off " + std::to_string(e.offFrame)
             : "remove at " + std::to_string(e.atFrame);
}

// "contacts[1]" of takes["x"].contacts[1]: the take has its own column.
std::string editLabel(const ContactEdit& e) {
  const size_t at = e.where.rfind("].contacts[");
  return at == std::string::npos ? e.where : e.where.substr(at + 2);
}

std::string contactText(const ContactInterval& c, const SourceFrames& frames) {
  int first = 0, last = 0;
  frames.toFileRange(c.first, c.last, first, last);
  return std::to_string(first) + "-" + std::to_string(last);
}

// "Annotations applied": what a reviewer audits. Every edit with its take, foot, frames and the
// steps it changed; the excluded takes with their reasons; the label overrides and notes.
void annotationsSection(std::ostringstream& md, const AnalysisResult& result) {
  const Annotations& a = result.annotations;
  const AnnotationsEffect effect = annotationsEffect(result);
  const int excluded = effect.excludedTakes, edits = effect.contactEdits,
            editedTakes = effect.editedTakes, labels = effect.labelOverrides;
  md << "## Annotations applied\n\nFrom `" << code(a.source) << "` (SHA-256 `" << a.sha256
     << "`): " << excluded << " take" << (excluded == 1 ? "" : "s") << " excluded, " << edits
     << " contact edit" << (edits == 1 ? "" : "s") << " on " << editedTakes << " take"
     << (editedTakes == 1 ? "" : "s") << ", " << labels << " label override"
     << (labels == 1 ? "" : "s") << ". Frames are the source file's own (0-based), "
     << "analysis frames in brackets; each edit applies to the take and, on the other foot, to "
        "its mirrored copy.\n\n";
  if (a.takes.empty()) md << "The file annotates no take.\n\n";
  if (excluded > 0) {
    md << "### Excluded takes\n\nLeft out of every graph, velocity bound and step clip (still "
          "analysed, below).\n\n| take | reason |\n|---|---|\n";
    for (const auto& kv : a.takes) {
      if (kv.second.excludeReason)
        md << "| " << text(kv.first) << " | " << text(*kv.second.excludeReason) << " |\n";
    }
    md << "\n";
  }
  if (edits > 0) {
    md << "### Contact edits\n\n| take | edit | foot | contact set (file frames) | detected "
          "contacts replaced or removed (file frames) | steps before | steps after |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const TakeAnalysis& t : result.takes) {
      if (t.take.mirrored) continue;
      for (const AppliedContactEdit& e : t.contactEdits) {
        // Analysis frames in brackets: what steps.csv and the studio count.
        std::string replaced;
        for (const ContactInterval& c : e.replaced) {
          replaced += (replaced.empty() ? "" : ", ") + contactText(c, t.sourceFrames) + " [" +
                      std::to_string(c.first) + "-" + std::to_string(c.last) + "]";
        }
        std::vector<Step> after;
        for (int i : e.stepsAfter) after.push_back(t.steps.steps[static_cast<size_t>(i)]);
        md << "| " << text(t.take.name()) << " | `" << code(editLabel(e.edit)) << "` "
           << editText(e.edit) << " | " << footName(e.edit.foot) << " | ";
        if (e.edit.kind == ContactEdit::Kind::Set) {
          md << e.edit.onFrame << "-" << e.edit.offFrame << " [" << e.firstFrame << "-"
             << e.lastFrame << "]";
        } else {
          md << "none";
        }
        md << " | " << (replaced.empty() ? "none" : replaced) << " | "
           << text(stepList(e.stepsBefore, t.sourceFrames)) << " | "
           << text(stepList(after, t.sourceFrames)) << " |\n";
      }
    }
    md << "\n";
    for (size_t i = 0; i < result.takes.size(); ++i) {
      const TakeAnalysis& t = result.takes[i];
      if (t.take.mirrored || t.stepsWithoutEdits < 0) continue;
      md << "- " << text(t.take.name()) << ": " << t.stepsWithoutEdits << " steps detected, "
         << t.steps.steps.size() << " with the edits";
      if (i + 1 < result.takes.size() && result.takes[i + 1].take.mirrored &&
          result.takes[i + 1].sourceIndex == t.sourceIndex) {
        const TakeAnalysis& m = result.takes[i + 1];
        md << " (mirrored copy: " << m.stepsWithoutEdits << " -> " << m.steps.steps.size() << ")";
      }
      md << "\n";
    }
    md << "\n";
  }
  if (labels > 0) {
    md << "### Label overrides\n\n| take | manifest actions | annotated labels |\n|---|---|---|\n";
    for (const TakeAnalysis& t : result.takes) {
      if (t.take.mirrored || !t.labelsFromAnnotations) continue;
      const auto source =
          std::find_if(result.table.provenance.takes.begin(), result.table.provenance.takes.end(),
                       [&](const TakeSource& s) { return s.id == t.take.id; });
      md << "| " << text(t.take.name()) << " | "
         << (source == result.table.provenance.takes.end() || source->actions.empty()
                 ? "(none)"
                 : joinLabels(source->actions))
         << " | " << joinLabels(t.labels) << " |\n";
    }
    md << "\n";
  }
  bool notes = false;
  for (const auto& kv : a.takes) {
    if (kv.second.note.empty()) continue;
    if (!notes) md << "### Notes\n\n| take | note |\n|---|---|\n";
    notes = true;
    md << "| " << text(kv.first) << " | " << text(kv.second.note) << " |\n";
  }
  if (notes) md << "\n";
}

void graphSection(std::ostringstream& md, const TransitionGraph& g) {
  const std::string rest = derivedFromRest(g);
  md << "### " << g.origin << " > " << g.target
     << (g.derived ? rest.empty() ? " (derived)" : " (derived from a " + rest + ")" : "") << "\n\n";
  md << "Key step at the velocity **" << keyExtremeName(g.extreme) << "**";
  if (g.derived) {
    md << "; derived by reversing the measured " << g.derivedFrom << " graph (no captures of "
       << g.origin << ">" << g.target << " under either rest label";
    if (!rest.empty()) {
      md << "; a " << rest << " played backwards is only an estimate: stops and starts are no "
         << "mirror images, docs/method.md";
    }
    md << ")";
  } else {
    std::set<std::string> captures;
    for (const TakeAlignment& a : g.takes) captures.insert(a.take.id);
    md << "; " << captures.size() << " capture" << (captures.size() == 1 ? "" : "s") << " ("
       << g.takes.size() << " take" << (g.takes.size() == 1 ? "" : "s")
       << " with mirrored copies); mean steps before/after the key "
       << fixedText(g.meanStepsBefore, 2) << " / " << fixedText(g.meanStepsAfter, 2)
       << " -> kept window " << -g.stepsBefore << ".." << g.stepsAfter;
  }
  md << ".\n\n";
  md << "| aligned step | mean m/s | min m/s | max m/s | std m/s | captures | takes | mean "
        "duration s |\n"
        "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const GraphPoint& p : g.points) {
    md << "| " << p.alignedStep << " | " << fixedText(p.meanMps, 2) << " | "
       << fixedText(p.minMps, 2) << " | " << fixedText(p.maxMps, 2) << " | "
       << fixedText(p.stdMps, 2) << " | " << p.count << " | " << p.takes << " | "
       << fixedText(p.meanDurationS, 3) << " |\n";
  }
  md << "\n";
  if (!g.takes.empty()) {
    md << "| take | key step | key m/s | window steps | kept | dropped |\n"
          "|---|---:|---:|---|---:|---:|\n";
    for (const TakeAlignment& a : g.takes) {
      int kept = 0;
      for (const AlignedStep& s : a.steps) kept += s.kept;
      md << "| " << text(a.take.name()) << " | " << a.keyStepIndex << " | "
         << fixedText(a.keySpeedMps, 2) << " | " << a.windowFirstStep << ".." << a.windowLastStep
         << " | " << kept << " | " << a.steps.size() - static_cast<size_t>(kept) << " |\n";
    }
    md << "\n";
  }
}

void takeSection(std::ostringstream& md, const TakeAnalysis& t, const TakeAnalysis* mirror) {
  md << "### " << text(t.take.name()) << "\n\n";
  md << "- participant: " << (t.participant.empty() ? "(none)" : text(t.participant))
     << "; labels: " << (t.labels.empty() ? "(none)" : joinLabels(t.labels))
     << (t.labelsFromClassification ? " (from the step classes: no manifest actions)" : "")
     << (t.labelsFromAnnotations ? " (from the annotations)" : "") << "\n";
  if (t.excluded) {
    md << "- **excluded** by the annotations: " << text(t.excludeReason)
       << " (in no graph, bound or clip)\n";
  }
  if (!t.contactEdits.empty()) {
    int edited = 0;
    for (const Step& s : t.steps.steps) edited += s.edited;
    md << "- contact edits: " << t.contactEdits.size() << " (" << edited << " step"
       << (edited == 1 ? "" : "s") << " edited; see \"Annotations applied\")\n";
  }
  for (const std::string& n : t.notes) md << "- load: " << text(n) << "\n";
  for (const Anomaly& a : t.anomalies) {
    // A skipped one is handled: what it was, not the advice to skip it.
    const bool skipped = t.anomalySkipped(a);
    md << "- anomaly (file frame " << a.frame << (skipped ? ", skipped" : "")
       << "): " << text(skipped ? anomalySummary(a) : a.message) << "\n";
  }
  if (t.failed) {
    md << "- **not analysed**: " << text(t.error) << "\n\n";
    return;
  }
  md << "- analysed " << t.frameCount << " frames at " << fixedText(1.0 / t.frameTimeS, 1)
     << " fps (" << fixedText(t.frameCount * t.frameTimeS, 2) << " s)";
  for (const auto& o : t.overrides) md << "; override " << o.first << " = " << o.second;
  md << "\n";
  const FootContacts& c = t.steps.contacts;
  auto fraction = [](const std::vector<unsigned char>& f) {
    if (f.empty()) return 0.0;
    return static_cast<double>(std::count(f.begin(), f.end(), 1)) / static_cast<double>(f.size());
  };
  md << "- contacts: left " << c.leftIntervals.size() << " ("
     << fixedText(100.0 * fraction(c.left), 0) << "% of frames), right " << c.rightIntervals.size()
     << " (" << fixedText(100.0 * fraction(c.right), 0) << "%); floor at "
     << fixedText(c.floorHeightM, 3) << " m\n";
  const auto& steps = t.steps.steps;
  int flights = 0;
  for (const Step& s : steps) flights += s.flight;
  md << "- steps: " << steps.size() << "; cadence " << fixedText(t.steps.cadenceStepsPerS, 2)
     << " steps/s; feet alternate on " << fixedText(100.0 * alternationRatio(steps), 0)
     << "% of steps; " << flights << " with a flight phase\n";
  md << "- classification: " << classHistogram(steps) << "\n";
  if (!t.phases.empty()) {
    md << "- phases:";
    for (const PhaseSpan& p : t.phases) {
      md << " " << p.action << " ";
      if (p.empty()) {
        md << "(no steps)";
      } else {
        md << p.firstStep << "-" << p.lastStep;
      }
      md << ";";
    }
    md << "\n";
  }
  if (!t.steps.rests.empty()) {
    md << "- rest:";
    for (const RestInterval& r : t.steps.rests) {
      md << " " << fixedText(r.first * t.frameTimeS, 2) << "-"
         << fixedText(r.last * t.frameTimeS, 2) << " s;";
    }
    md << "\n";
  }
  for (const TransitionWindow& w : t.transitions) {
    md << "- transition " << w.origin << ">" << w.target << ": ";
    if (w.empty()) {
      md << "not measured: " << text(w.notMeasured) << "\n";
      continue;
    }
    md << "window steps " << w.firstStep << "-" << w.lastStep;
    if (w.keyStepIndex >= 0) {
      md << ", key step " << w.keyStepIndex << " ("
         << fixedText(steps[static_cast<size_t>(w.keyStepIndex)].speedMps, 2) << " m/s)";
    }
    md << "\n";
  }
  if (!t.disagreements.empty()) {
    md << "- label/classification disagreements: " << t.disagreements.size() << "\n";
    for (const PhaseDisagreement& d : t.disagreements) {
      md << "  - " << (d.major ? "**major** " : "") << text(d.message) << "\n";
    }
  }
  for (const std::string& w : t.warnings) md << "- warning: " << text(w) << "\n";
  if (mirror) {
    md << "- mirrored copy: ";
    if (mirror->failed) {
      md << "**not analysed**: " << text(mirror->error) << "\n";
    } else {
      int sameClass = 0;
      const size_t n = std::min(mirror->steps.steps.size(), steps.size());
      for (size_t i = 0; i < n; ++i)
        sameClass += mirror->steps.steps[i].actionClass == steps[i].actionClass;
      md << mirror->steps.steps.size() << " steps";
      if (mirror->steps.steps.size() != steps.size()) md << " (**differs** from the original)";
      md << ", " << sameClass << " with the original's class\n";
    }
  }
  if (!steps.empty()) {
    md << "\n<details><summary>" << steps.size() << " steps</summary>\n\n"
       << "| step | foot | frames | s | m/s | length m | rise m | flight | rest | class | phase "
          "|\n"
          "|---:|---|---|---|---:|---:|---:|---|---|---|---|\n";
    for (const Step& s : steps) {
      md << "| " << s.index << (s.edited ? " (edited)" : "") << " | " << footName(s.foot) << " | "
         << s.startFrame << "-" << s.endFrame << " | " << fixedText(s.startS, 2) << "-"
         << fixedText(s.endS, 2) << " | " << fixedText(s.speedMps, 2) << " | "
         << fixedText(s.lengthM, 2) << " | " << fixedText(s.rootRiseM, 2) << " | "
         << (s.flight ? "yes" : "") << " | " << restName(s) << " | "
         << actionClassName(s.actionClass) << " | " << t.phaseOf(s.index) << " |\n";
    }
    md << "\n</details>\n";
  }
  md << "\n";
}

}  // namespace

std::string reportMarkdown(const AnalysisResult& result, const GaitOverview& gait,
                           const ReportContext& context) {
  const LookupTable& table = result.table;
  std::ostringstream md;
  md << "# stepgraph analysis report\n\n";
  md << "- input: `" << code(context.input) << "`\n";
  md << "- software: stepgraph " << table.provenance.softwareVersion << "; created "
     << table.provenance.createdUtc << "\n";
  md << "- config: "
     << (context.configPath.empty() ? "built-in defaults" : "`" + code(context.configPath) + "`")
     << "\n";
  auto param = [&](const char* key) {
    const auto it = table.provenance.parameters.find(key);
    return it == table.provenance.parameters.end() ? std::string("?") : it->second;
  };
  md << "- mirror: " << param("analysis.mirror") << "; resample: " << param("analysis.resample");
  if (param("analysis.resample") == "true")
    md << " (to " << fixedText(1.0 / table.analysisFrameTimeS, 1) << " fps)";
  md << "; inverse graphs: " << param("analysis.inverse_mode") << "\n";
  if (context.loadSeconds > 0.0)
    md << "- load time: " << fixedText(context.loadSeconds, 3) << " s\n";
  if (context.analysisSeconds > 0.0) {
    md << "- analysis time" << (context.loadSeconds > 0.0 ? "" : " (load included)") << ": "
       << fixedText(context.analysisSeconds, 3) << " s\n";
  }

  int originals = 0, failed = 0, measured = 0, derived = 0;
  for (const TakeAnalysis& t : result.takes) {
    if (t.take.mirrored) continue;
    ++originals;
    failed += t.failed;
  }
  for (const auto& kv : table.graphs) (kv.second.derived ? derived : measured)++;
  md << "\n## Summary\n\n";
  md << "| | |\n|---|---:|\n";
  md << "| takes analysed | " << originals - failed << " |\n";
  md << "| takes not analysed (detection failed) | " << failed << " |\n";
  md << "| load failures and bad manifest rows | " << context.failures.size() << " |\n";
  md << "| manifest rows ignored (skeleton, doc) | " << context.ignoredRows << " |\n";
  md << "| take transitions measured (copies included) | " << result.transitionsAnalysed << " |\n";
  md << "| graphs measured | " << measured << " |\n";
  md << "| graphs derived by inversion | " << derived << " |\n";
  md << "| pairs served by a measured graph under the other rest label | "
     << table.restAliases.size() << " |\n";
  md << "| step clips indexed | " << table.clips.size() << " |\n";
  int markerTakes = 0;
  for (const TakeAnalysis& t : result.takes) markerTakes += t.markerTake && !t.take.mirrored;
  if (markerTakes > 0) {
    md << "| marker takes (C3D: in the graphs, no synthesis clips) | " << markerTakes << " |\n";
  }
  if (result.annotations.active()) {
    int excluded = 0;
    for (const TakeAnalysis& t : result.takes) excluded += t.excluded && !t.take.mirrored;
    md << "| takes excluded by the annotations | " << excluded << " |\n";
  }
  md << "\n";

  if (!context.failures.empty()) {
    md << "## Load failures\n\nThese takes were skipped; everything else was analysed.\n\n";
    for (const LoadFailure& f : context.failures) md << "- `" << code(f.text()) << "`\n";
    md << "\n";
  }

  if (result.annotations.active()) annotationsSection(md, result);

  md << "## Takes to check\n\n";
  int flagged = 0;
  for (const TakeAnalysis& t : result.takes) {
    // An excluded take has been checked: the annotations say why it is out.
    if (t.take.mirrored || t.excluded) continue;
    auto c = concerns(t);
    // Gait measures outside the norms that the take's speed does not explain (Gait section).
    for (const GaitTakeReport& g : gait.takes) {
      if (g.take != &t || !g.needsCheck()) continue;
      for (const GaitFlag& f : g.flags) {
        if (!f.explainedBySpeed) c.push_back("gait: " + f.message);
      }
    }
    if (t.markerTake) {
      int unmatched = 0;
      for (const EventOffset& e : t.labEvents.events) unmatched += e.inTake && !e.matched;
      if (unmatched > 0) {
        c.push_back(std::to_string(unmatched) + " lab event" + (unmatched == 1 ? "" : "s") +
                    " without a detected one within " + fixedText(1000.0 * kEventMatchS, 0) +
                    " ms (Lab events against detection)");
      }
    }
    if (c.empty()) continue;
    ++flagged;
    md << "- **" << text(t.take.name()) << "**: ";
    for (size_t i = 0; i < c.size(); ++i) md << (i ? "; " : "") << text(c[i]);
    md << "\n";
  }
  if (flagged == 0) md << "Nothing stands out.\n";
  md << "\n";
  // The sanity rule: a graph keyed on its max (min) has its highest (lowest) mean at the key.
  md << "### Graphs to check\n\n";
  if (result.graphChecks.empty()) {
    md << "Every graph's key step holds the extreme of its means that Table I gives.\n";
  }
  for (const GraphCheck& g : result.graphChecks) {
    md << "- **" << text(g.origin) << " > " << text(g.target) << "**: " << text(g.message) << "\n";
  }
  md << "\n";

  md << "## Velocity bounds\n\nPer action, from the steps classified as it (labels that are no "
        "class, such as stop, from the steps of their phases); percentiles "
     << param("analysis.bounds_lower_percentile") << " and "
     << param("analysis.bounds_upper_percentile")
     << " of the step speeds. The rest actions (stand, stop) start at 0 m/s: rest is standing "
        "still.\n\n| action | vmin m/s | vmax m/s | steps |\n|---|---:|---:|---:|\n";
  for (const auto& kv : table.bounds) {
    md << "| " << text(kv.first) << " | " << fixedText(kv.second.minMps, 2) << " | "
       << fixedText(kv.second.maxMps, 2) << " | " << kv.second.stepCount << " |\n";
  }
  md << "\n" << gaitReportSection(gait) << labEventsReportSection(result);
  md << "## Transition graphs\n\n";
  if (table.graphs.empty()) md << "No transition was measured.\n\n";
  for (const auto& kv : table.graphs) {
    if (!kv.second.derived) graphSection(md, kv.second);
  }
  if (!table.restAliases.empty()) {
    md << "### Rest under the other label\n\nStand and stop both mean standing still: these "
          "pairs have no captures of their own, and a request for one gets the measured graph "
          "of the same meaning (not the opposite direction reversed).\n\n"
          "| pair | served by the measured |\n|---|---|\n";
    for (const auto& [pair, servedBy] : table.restAliases) {
      md << "| " << text(pair.first) << " > " << text(pair.second) << " | " << text(servedBy.first)
         << " > " << text(servedBy.second) << " |\n";
    }
    md << "\n";
  }
  for (const auto& kv : table.graphs) {
    if (kv.second.derived) graphSection(md, kv.second);
  }

  md << "## Table I as used\n\nKey step at the velocity max or min per (origin, target), rows "
        "the origin; * = the cell is derived by inversion in the table (measured captures still "
        "win); *ext* = an extension of the paper's Table I (rest and the stair turn, "
        "docs/method.md).\n\n"
        "| origin \\ target |";
  std::vector<std::string> actions = TableI::actions();
  for (const auto& a : actions) md << " " << a << " |";
  md << "\n|---|";
  for (size_t i = 0; i < actions.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& o : actions) {
    md << "| **" << o << "** |";
    for (const auto& g : actions) {
      const auto it = table.provenance.parameters.find("table_i." + o + ">" + g);
      const bool extension = o != g && !TableI::isPaperCell(o, g);
      md << " " << (it == table.provenance.parameters.end() ? "" : it->second)
         << (extension && it != table.provenance.parameters.end() ? " *ext*" : "") << " |";
    }
    md << "\n";
  }
  md << "\n## Takes\n\n";
  for (size_t i = 0; i < result.takes.size(); ++i) {
    const TakeAnalysis& t = result.takes[i];
    if (t.take.mirrored) continue;
    const TakeAnalysis* mirror = nullptr;
    if (i + 1 < result.takes.size() && result.takes[i + 1].take.mirrored &&
        result.takes[i + 1].sourceIndex == t.sourceIndex) {
      mirror = &result.takes[i + 1];
    }
    takeSection(md, t, mirror);
  }
  return md.str();
}

std::vector<OutputFile> analysisOutputFiles(const std::filesystem::path& dir,
                                            const AnalysisResult& result, const GaitOverview& gait,
                                            const ReportContext& context) {
  // This runs after the parallel per-take analysis, on the run's serial tail, and lookup.json is
  // about 60 % of the formatting (callgrind, the shared corpus): it is built on a thread of its
  // own while the CSVs and the report are built here. Both only read the result.
  std::future<std::string> lookup = std::async(
      std::launch::async, [&] { return lookupTableToJson(result.table, dir / "lookup.json"); });
  std::string steps = stepsCsv(result);
  std::string graphs = graphsCsv(result.table);
  std::string gaitText = gaitCsv(gait);
  std::string report = reportMarkdown(result, gait, context);
  std::vector<OutputFile> files;
  files.push_back(OutputFile::bytes("lookup.json", lookup.get()));
  files.push_back(OutputFile::bytes("steps.csv", std::move(steps)));
  files.push_back(OutputFile::bytes("graphs.csv", std::move(graphs)));
  files.push_back(OutputFile::bytes("gait.csv", std::move(gaitText)));
  files.push_back(OutputFile::bytes("report.md", std::move(report)));
  return files;
}

std::vector<OutputFile> analysisOutputFilesFormattedAsWritten(
    const std::filesystem::path& dir, const AnalysisResult& result,
    std::shared_ptr<const GaitOverview> gait, const ReportContext& context) {
  // Each file formats its own bytes on the thread writeFileSet writes it on: the five
  // formatters and the clip database's copy run side by side instead of one after another on
  // the run's serial tail. They only read the result.
  std::vector<OutputFile> files;
  files.push_back({"lookup.json", [&result, dir](AtomicFile& f) {
                     f.write(lookupTableToJson(result.table, dir / "lookup.json"));
                   }});
  files.push_back({"steps.csv", [&result](AtomicFile& f) { f.write(stepsCsv(result)); }});
  files.push_back({"graphs.csv", [&result](AtomicFile& f) { f.write(graphsCsv(result.table)); }});
  files.push_back({"gait.csv", [gait](AtomicFile& f) { f.write(gaitCsv(*gait)); }});
  files.push_back({"report.md", [&result, gait, &context](AtomicFile& f) {
                     f.write(reportMarkdown(result, *gait, context));
                   }});
  return files;
}

}  // namespace stepgraph::io
