#include "Session.h"

#include <QFileInfo>
#include <QObject>
#include <algorithm>
#include <map>
#include <string_view>

#include "stepgraph/analytics/RestEquivalence.h"

namespace stepgraph::studio {

namespace {

/// "cmu09" < "cmu14" < "cmu127": runs of digits compare by value, the rest byte by byte.
bool naturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      size_t ei = i, ej = j;
      while (ei < a.size() && digit(a[ei])) ++ei;
      while (ej < b.size() && digit(b[ej])) ++ej;
      // Leading zeros do not change the value: compare without them, then by length.
      size_t si = i, sj = j;
      while (si + 1 < ei && a[si] == '0') ++si;
      while (sj + 1 < ej && b[sj] == '0') ++sj;
      const std::string_view na(a.data() + si, ei - si), nb(b.data() + sj, ej - sj);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei, j = ej;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}

std::string countText(size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

TakeRow takeRow(const TakeAnalysis& t, const TransitionWindow* window,
                const TransitionGraph* graph) {
  TakeRow row;
  row.take = t.take;
  // The participant groups the takes already: the file name says which take it is (the full
  // id is in the tooltip).
  // Without the extension (the tooltip has the file): in a 230 px dock "127_05.amc (mirrored)"
  // was cut to "127_05.a...", the same for the take and its copy.
  const size_t slash = t.take.id.find_last_of('/');
  std::string file = slash == std::string::npos ? t.take.id : t.take.id.substr(slash + 1);
  if (const size_t dot = file.find_last_of('.'); dot != std::string::npos && dot > 0)
    file.erase(dot);
  row.label = file + (t.take.mirrored ? " (mirrored)" : "");
  row.stepCount = static_cast<int>(t.steps.steps.size());
  if (!t.labels.empty()) {
    std::string labels;
    for (const std::string& l : t.labels) labels += (labels.empty() ? "" : ">") + l;
    row.details.push_back("labels: " + labels +
                          (t.labelsFromClassification ? " (from the step classes)" : ""));
  }
  for (const std::string& note : t.notes) row.details.push_back(note);

  for (const Step& s : t.steps.steps) row.editedSteps += s.edited ? 1 : 0;
  if (!t.contactEdits.empty()) {
    row.details.push_back(countText(t.contactEdits.size(), "contact edit", "contact edits") +
                          " from the annotations (" +
                          countText(static_cast<size_t>(row.editedSteps), "step", "steps") +
                          " edited)");
  }
  if (t.labelsFromAnnotations) row.details.push_back("labels from the annotations");
  if (t.excluded) {
    row.status = TakeStatus::Excluded;
    row.summary = "excluded: " + t.excludeReason;
    row.details.push_back("excluded by the annotations: " + t.excludeReason +
                          " (in no graph, bound or clip)");
    return row;
  }
  if (t.failed) {
    row.status = TakeStatus::Dropped;
    row.summary = "dropped: not analysed";
    row.details.push_back(t.error);
    return row;
  }
  // Dropped from this transition: its window had no steps, or the alignment skipped it.
  if (window) {
    bool aligned = false;
    if (graph) {
      for (const TakeAlignment& a : graph->takes) aligned |= a.take == t.take;
    }
    if (window->empty() || !aligned) {
      row.status = TakeStatus::Dropped;
      row.summary = "dropped from this transition";
      row.details.push_back(window->empty() ? "no steps fall in this transition's window"
                                            : "the alignment skipped this take");
    } else {
      int dropped = 0;
      for (unsigned char k : window->kept) dropped += k ? 0 : 1;
      row.details.push_back(countText(window->kept.size(), "step", "steps") + " in the window, " +
                            countText(static_cast<size_t>(dropped), "step", "steps") +
                            " outside the trimmed window; key step " +
                            std::to_string(window->keyStepIndex));
    }
  }
  for (const PhaseDisagreement& d : t.disagreements) row.details.push_back(d.message);
  for (const std::string& w : t.warnings) row.details.push_back("warning: " + w);
  // Anomalies in skipped frames were handled: the notes above say so.
  for (const Anomaly& a : t.anomalies) {
    if (!t.anomalySkipped(a)) row.details.push_back("anomaly: " + a.message);
  }
  if (row.status == TakeStatus::Dropped) return row;

  int major = 0;
  for (const PhaseDisagreement& d : t.disagreements) major += d.major ? 1 : 0;
  if (!t.disagreements.empty()) {
    row.status = TakeStatus::Disagreements;
    row.summary = countText(t.disagreements.size(), "disagreement", "disagreements");
    if (major > 0) row.summary += " (" + std::to_string(major) + " major)";
    if (!t.warnings.empty())
      row.summary += ", " + countText(t.warnings.size(), "warning", "warnings");
  } else if (!t.warnings.empty()) {
    row.status = TakeStatus::Warnings;
    row.summary = countText(t.warnings.size(), "warning", "warnings");
  } else {
    row.status = TakeStatus::Loaded;
    row.summary = "loaded, " + countText(t.steps.steps.size(), "step", "steps");
  }
  if (row.editedSteps > 0) row.summary += ", edited";
  return row;
}

}  // namespace

QString sessionTitle(const Session& session) {
  QString what;
  if (session.inputs.size() == 1) {
    what = QFileInfo(QString::fromStdString(session.inputs.front().string())).fileName();
    if (what.isEmpty()) what = QString::fromStdString(session.inputs.front().string());
  } else {
    what = QObject::tr("%1 inputs").arg(session.inputs.size());
  }
  QString text = QObject::tr("%1: %2 takes, %3 transitions")
                     .arg(what)
                     .arg(session.takes.size())
                     .arg(session.table().graphs.size());
  if (!session.failures.empty())
    text += QObject::tr(", %1 failed to load").arg(session.failures.size());
  return text;
}

SessionTree sessionTree(const Session& session) {
  const AnalysisResult& result = session.result;
  SessionTree tree;
  std::vector<std::string> order;  // participants in take order
  std::map<std::string, ParticipantRow> participants;
  std::map<std::string, std::map<std::pair<std::string, std::string>, TransitionRow>> transitions;
  for (const TakeAnalysis& t : result.takes) {
    const std::string who = t.participant.empty() ? std::string("(no participant)") : t.participant;
    if (!participants.count(who)) {
      order.push_back(who);
      participants[who].name = who;
    }
    ++tree.takeCount;
    bool placed = false;
    for (const TransitionWindow& w : t.transitions) {
      const auto key = std::make_pair(w.origin, w.target);
      TransitionRow& row = transitions[who][key];
      row.origin = w.origin;
      row.target = w.target;
      row.takes.push_back(takeRow(t, &w, result.table.findGraph(w.origin, w.target)));
      placed = true;
    }
    if (!placed) participants[who].otherTakes.push_back(takeRow(t, nullptr, nullptr));
  }
  // Participants in natural order (cmu09, cmu14, cmu127), not in the manifest's.
  std::stable_sort(order.begin(), order.end(), naturalLess);
  for (const std::string& who : order) {
    ParticipantRow row = participants[who];
    for (auto& [key, transition] : transitions[who]) {
      if (const TransitionGraph* g = result.table.findGraph(key.first, key.second)) {
        transition.note = std::to_string(g->stepsBefore) + "+1+" + std::to_string(g->stepsAfter) +
                          ", key " + keyExtremeName(g->extreme);
        transition.tooltip = "kept window: " + std::to_string(g->stepsBefore) +
                             " steps before the key step, the key, " +
                             std::to_string(g->stepsAfter) + " after; the key step is the " +
                             "velocity " + (g->extreme == KeyExtreme::Max ? "maximum" : "minimum") +
                             " (Table I); " + std::to_string(g->takes.size()) +
                             " takes in the graph";
      } else {
        transition.note = "not measured";
      }
      row.transitions.push_back(std::move(transition));
    }
    tree.participants.push_back(std::move(row));
  }
  for (const auto& [key, graph] : result.table.graphs) {
    if (!graph.derived) continue;
    TransitionRow row;
    row.origin = key.first;
    row.target = key.second;
    row.derived = true;
    // "derived from a start (stand>walk)": a reversed start or stop is no measurement of it.
    row.note = derivedNote(graph);
    row.tooltip = "derived by inverting the measured " + graph.derivedFrom + " graph";
    tree.derived.push_back(std::move(row));
  }
  for (const io::LoadFailure& f : session.failures) {
    const std::string summary =
        f.line > 0 ? "line " + std::to_string(f.line) + ": " + f.message : f.message;
    tree.failures.push_back({f.file, summary, f.text()});
  }
  return tree;
}

}  // namespace stepgraph::studio
