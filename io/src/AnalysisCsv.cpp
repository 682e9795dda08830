// steps.csv and graphs.csv (AnalysisOutputs.h).
#include <string>

#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AnalysisOutputs.h"

namespace stepgraph::io {

namespace {

// RFC 4180: quote fields holding a comma, a quote or a line break.
void field(std::string& out, const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) {
    out += value;
    return;
  }
  out += '"';
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void number(std::string& out, double v) {
  out += fixedText(v, 6);
}

}  // namespace

std::string stepsCsv(const AnalysisResult& result) {
  std::string out = kStepsCsvHeader;
  out += '\n';
  for (const TakeAnalysis& t : result.takes) {
    if (t.failed || t.excluded) continue;
    const bool single = t.labels.size() == 1;
    auto row = [&](const Step& s, const TransitionWindow* w, size_t k) {
      field(out, t.take.name());
      out += ',';
      field(out, t.participant);
      out += ',';
      if (w) field(out, w->origin);
      out += ',';
      if (w) field(out, w->target);
      out += ',' + std::to_string(s.index) + ',';
      if (w && w->keyStepIndex >= 0) out += std::to_string(w->alignedIndex[k]);
      out += ',';
      if (w) {
        out += w->keyStepIndex >= 0 && w->kept[k] ? '1' : '0';
      } else {
        out += single ? '1' : '0';
      }
      out += ',';
      out += footName(s.foot);
      out += ',' + std::to_string(s.startFrame) + ',' + std::to_string(s.endFrame) + ',';
      number(out, s.startS);
      out += ',';
      number(out, s.endS);
      out += ',';
      number(out, s.speedMps);
      out += ',';
      out += actionClassName(s.actionClass);
      out += ',';
      field(out, t.take.id);
      out += t.take.mirrored ? ",1," : ",0,";
      out += s.fromRest ? "from" : s.toRest ? "to" : "";
      out += s.edited ? ",1\n" : ",0\n";
    };
    for (const Step& s : t.steps.steps) {
      bool inAny = false;
      for (const TransitionWindow& w : t.transitions) {
        if (w.empty() || s.index < w.firstStep || s.index > w.lastStep) continue;
        inAny = true;
        row(s, &w, static_cast<size_t>(s.index - w.firstStep));
      }
      if (!inAny) row(s, nullptr, 0);
    }
  }
  return out;
}

std::string graphsCsv(const LookupTable& table) {
  std::string out = kGraphsCsvHeader;
  out += '\n';
  for (const auto& kv : table.graphs) {
    const TransitionGraph& g = kv.second;
    for (const GraphPoint& p : g.points) {
      field(out, g.origin);
      out += ',';
      field(out, g.target);
      out += ',' + std::to_string(p.alignedStep) + ',';
      number(out, p.meanMps);
      out += ',';
      number(out, p.minMps);
      out += ',';
      number(out, p.maxMps);
      out += ',';
      number(out, p.stdMps);
      out += ',' + std::to_string(p.count) + ',';
      out += g.derived ? '1' : '0';
      out += ',' + std::to_string(p.takes);
      out += '\n';
    }
  }
  return out;
}

}  // namespace stepgraph::io
