// gait.csv (GaitCsv.h): writer and reader.
#include "stepgraph/io/GaitCsv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace {

// The columns before, between and after the measure blocks.
constexpr const char* kLeadColumns[] = {"row",       "take",    "participant",  "action",
                                        "step",      "foot",    "leading_foot", "start_frame",
                                        "end_frame", "start_s", "end_s",        "partial"};
constexpr const char* kTailColumns[] = {"leg_length_m",
                                        "froude",
                                        "dimensionless_speed",
                                        "step_length_per_leg_length",
                                        "si_step_length_pct",
                                        "si_step_time_pct",
                                        "si_stance_pct",
                                        "frame_time_s",
                                        "takes",
                                        "flags"};
constexpr size_t kLead = sizeof kLeadColumns / sizeof *kLeadColumns;
constexpr size_t kTail = sizeof kTailColumns / sizeof *kTailColumns;
constexpr size_t kColumns = kLead + kGaitMeasureCount + 2 + 2 * kGaitMeasureCount + kTail;

std::string makeHeader() {
  std::string h;
  auto add = [&](const std::string& c) { h += (h.empty() ? "" : ",") + c; };
  for (const char* c : kLeadColumns) add(c);
  for (const GaitMeasureInfo& m : gaitMeasures()) add(m.key);
  add("steps");
  add("complete_steps");
  for (const GaitMeasureInfo& m : gaitMeasures()) add(std::string(m.key) + "_sd");
  for (const GaitMeasureInfo& m : gaitMeasures()) add(std::string(m.key) + "_cv_pct");
  for (const char* c : kTailColumns) add(c);
  return h;
}

// RFC 4180: quote fields holding a comma, a quote or a line break.
void text(std::string& out, const std::string& value) {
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
  if (!std::isfinite(v)) return;  // not measured: an empty field
  out += fixedText(v, 6);
}

// One row being written: fields separated by commas.
class Row {
 public:
  explicit Row(std::string& out) : out_(out) {}
  Row& str(const std::string& v) {
    sep();
    text(out_, v);
    return *this;
  }
  Row& num(double v) {
    sep();
    number(out_, v);
    return *this;
  }
  Row& count(int v) {
    sep();
    if (v >= 0) out_ += std::to_string(v);
    return *this;
  }
  Row& blank(size_t n = 1) {
    for (size_t i = 0; i < n; ++i) sep();
    return *this;
  }
  void end() { out_ += '\n'; }

 private:
  void sep() {
    if (started_) out_ += ',';
    started_ = true;
  }
  std::string& out_;
  bool started_ = false;
};

void summaryColumns(Row& r, const GaitSummary& s, double frameTimeS, const std::string& flags) {
  for (const GaitMeasureInfo& m : gaitMeasures()) r.num(s.stat(m.measure).mean);
  r.count(s.steps).count(s.completeSteps);
  for (const GaitMeasureInfo& m : gaitMeasures()) r.num(s.stat(m.measure).sd);
  for (const GaitMeasureInfo& m : gaitMeasures()) r.num(s.stat(m.measure).cvPct);
  r.num(s.legLengthM > 0.0 ? s.legLengthM : kGaitNaN)
      .num(s.froude)
      .num(s.dimensionlessSpeed)
      .num(s.stepLengthPerLegLength)
      .num(s.stepLength.indexPct)
      .num(s.stepTime.indexPct)
      .num(s.stance.indexPct)
      .num(frameTimeS)
      .count(s.takes)
      .str(flags);
  r.end();
}

// --- reading ---

struct Record {
  int line = 0;
  std::vector<std::string> fields;
};

// RFC 4180 records (quoted fields may hold commas, quotes and line breaks). Line ends are
// \n, \r\n or \r.
std::vector<Record> records(const std::string& text, const std::string& display) {
  std::vector<Record> out;
  size_t i = 0;
  int line = 1;
  const size_t n = text.size();
  while (i < n) {
    Record r;
    r.line = line;
    std::string field;
    bool done = false;
    while (!done) {
      if (i < n && text[i] == '"') {
        const int openLine = line;
        ++i;
        for (;;) {
          if (i >= n)
            throw ParseError(display, openLine,
                             "unterminated quoted field (expected a closing \")");
          const char c = text[i++];
          if (c == '"') {
            if (i < n && text[i] == '"') {
              field += '"';
              ++i;
              continue;
            }
            break;
          }
          if (c == '\n' || (c == '\r' && !(i < n && text[i] == '\n'))) ++line;
          field += c;
        }
        if (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          throw ParseError(display, line, "text after a closing quote (expected , or a line end)");
        }
      } else {
        while (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r') field += text[i++];
      }
      r.fields.push_back(std::move(field));
      field.clear();
      if (i >= n) {
        done = true;
      } else if (text[i] == ',') {
        ++i;
      } else {
        if (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') ++i;
        ++i;
        ++line;
        done = true;
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

double parseNumber(const std::string& s, const std::string& column, const Record& r,
                   const std::string& display) {
  if (s.empty()) return kGaitNaN;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    throw ParseError(display, r.line,
                     "column " + column + ": '" + s +
                         "' is not a number (expected a decimal "
                         "number or an empty field)");
  }
  return v;
}

int parseCount(const std::string& s, const std::string& column, const Record& r,
               const std::string& display) {
  if (s.empty()) return -1;
  const double v = parseNumber(s, column, r, display);
  if (v < 0.0 || v > 2147483647.0 || v != std::floor(v)) {
    throw ParseError(display, r.line,
                     "column " + column + ": '" + s +
                         "' is not a count (expected a whole "
                         "number >= 0 or an empty field)");
  }
  return static_cast<int>(v);
}

}  // namespace

const std::string& gaitCsvHeader() {
  static const std::string kHeader = makeHeader();
  return kHeader;
}

std::string gaitCsv(const GaitOverview& overview) {
  std::string out = gaitCsvHeader();
  out += '\n';
  for (const GaitTakeReport& t : overview.takes) {
    const TakeAnalysis& a = *t.take;
    for (const GaitStep& s : a.gait.steps) {
      Row r(out);
      r.str("step").str(a.take.id).str(t.participant).str(t.action);
      r.count(s.index).str(footName(s.foot)).str(footName(s.leadingFoot));
      r.count(s.startFrame).count(s.endFrame).num(s.startS).num(s.endS);
      r.str(gaitPartialText(s.partial));
      for (const GaitMeasureInfo& m : gaitMeasures()) r.num(gaitValue(s, m.measure));
      r.blank(2 + 2 * kGaitMeasureCount);
      r.num(a.gait.legLengthM > 0.0 ? a.gait.legLengthM : kGaitNaN);
      r.blank(6);
      r.num(a.gait.frameTimeS);
      r.blank(2);
      r.end();
    }
    std::string flags;
    for (const GaitFlag& f : t.flags) flags += (flags.empty() ? "" : "; ") + gaitFlagText(f);
    Row r(out);
    r.str("take").str(a.take.id).str(t.participant).str(t.action).blank(8);
    summaryColumns(r, t.summary, a.gait.frameTimeS, flags);
  }
  for (const GaitParticipantReport& p : overview.participants) {
    Row r(out);
    r.str("participant").str("").str(p.participant).str(p.action).blank(8);
    summaryColumns(r, p.summary, p.summary.frameTimeS, "");
  }
  return out;
}

std::vector<GaitCsvRow> readGaitCsv(const std::string& text, const std::string& display) {
  const std::vector<Record> recs = records(text, display);
  if (recs.empty()) throw ParseError(display, 0, "empty file (expected the gait.csv header)");
  std::string header;
  for (const std::string& f : recs.front().fields) header += (header.empty() ? "" : ",") + f;
  if (header != gaitCsvHeader()) {
    throw ParseError(display, 1, "not a gait.csv header (expected " + gaitCsvHeader() + ")");
  }
  const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    const std::string& h = gaitCsvHeader();
    size_t start = 0;
    for (size_t at = h.find(',');; at = h.find(',', start)) {
      v.push_back(h.substr(start, at == std::string::npos ? std::string::npos : at - start));
      if (at == std::string::npos) break;
      start = at + 1;
    }
    return v;
  }();
  std::vector<GaitCsvRow> rows;
  for (size_t k = 1; k < recs.size(); ++k) {
    const Record& rec = recs[k];
    if (rec.fields.size() == 1 && rec.fields.front().empty()) continue;  // a blank line
    if (rec.fields.size() != kColumns) {
      throw ParseError(display, rec.line,
                       std::to_string(rec.fields.size()) + " fields (expected " +
                           std::to_string(kColumns) + ", as the header)");
    }
    size_t c = 0;
    auto next = [&]() -> const std::string& { return rec.fields[c++]; };
    auto num = [&]() {
      const size_t at = c;
      return parseNumber(next(), names[at], rec, display);
    };
    auto count = [&]() {
      const size_t at = c;
      return parseCount(next(), names[at], rec, display);
    };
    GaitCsvRow row;
    row.line = rec.line;
    row.values.fill(kGaitNaN);
    row.sd.fill(kGaitNaN);
    row.cvPct.fill(kGaitNaN);
    row.row = next();
    if (row.row != "step" && row.row != "take" && row.row != "participant") {
      throw ParseError(display, rec.line,
                       "row '" + row.row + "' (expected step, take or participant)");
    }
    row.take = next();
    row.participant = next();
    row.action = next();
    row.step = count();
    row.foot = next();
    row.leadingFoot = next();
    row.startFrame = count();
    row.endFrame = count();
    row.startS = num();
    row.endS = num();
    row.partial = next();
    for (double& v : row.values) v = num();
    row.steps = count();
    row.completeSteps = count();
    for (double& v : row.sd) v = num();
    for (double& v : row.cvPct) v = num();
    row.legLengthM = num();
    row.froude = num();
    row.dimensionlessSpeed = num();
    row.stepLengthPerLegLength = num();
    row.siStepLengthPct = num();
    row.siStepTimePct = num();
    row.siStancePct = num();
    row.frameTimeS = num();
    row.takes = count();
    row.flags = next();
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace stepgraph::io
