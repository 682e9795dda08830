// gait.csv: written from an analysis' gait overview and read back (every value to its six
// decimals), and malformed files refused with the line and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stepgraph/analytics/GaitAnalysis.h"
#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/GaitCsv.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

// A walk of `strikes` alternating strikes every 33 frames, stance 40 frames, 0.7 m steps,
// feet 0.16 m apart, along +Z; the first contact (right) cut by frame 0.
TakeGait constructedGait(int strikes, double stepLengthM, double legLengthM) {
  GaitInput in;
  in.frameTimeS = 1.0 / 60.0;
  in.frameCount = 20 + (strikes - 1) * 33 + 11;
  in.legLengthM = legLengthM;
  in.leftFootM.assign(static_cast<size_t>(in.frameCount), Eigen::Vector3d::Zero());
  in.rightFootM = in.leftFootM;
  for (int k = -1; k < strikes; ++k) {
    const int first = std::max(0, 20 + 33 * k);
    const int last = std::min(in.frameCount - 1, 20 + 33 * k + 39);
    const bool left = k % 2 == 0;
    (left ? in.leftContacts : in.rightContacts).push_back({first, last, 0.0});
    auto& track = left ? in.leftFootM : in.rightFootM;
    for (int f = first; f < in.frameCount; ++f) {
      track[static_cast<size_t>(f)] = {left ? 0.08 : -0.08, 0.05, stepLengthM * k};
    }
  }
  for (int f = 0; f < in.frameCount; ++f) {
    in.rootM.emplace_back(0.0, 0.95, stepLengthM * (f - 20) / 33.0);
  }
  in.steps = strikeToStrikeSteps(in);
  return computeGait(in);
}

AnalysisResult constructedResult() {
  AnalysisResult r;
  auto take = [](const std::string& id, const std::string& participant,
                 std::vector<std::string> labels, TakeGait gait) {
    TakeAnalysis t;
    t.take = {id, false};
    t.participant = participant;
    t.labels = std::move(labels);
    t.gait = std::move(gait);
    return t;
  };
  r.takes.push_back(take("p1/walk_a.bvh", "p1", {"walk"}, constructedGait(8, 0.70, 0.9)));
  TakeAnalysis mirror = take("p1/walk_a.bvh", "p1", {"walk"}, constructedGait(8, 0.70, 0.9));
  mirror.take.mirrored = true;  // left out: it repeats its take
  r.takes.push_back(mirror);
  // A quoted id: a comma, a quote.
  r.takes.push_back(take("p1/walk, \"b\".bvh", "p1", {"walk"}, constructedGait(6, 0.50, 0.9)));
  r.takes.push_back(take("p2/start.bvh", "p2", {"stand", "walk"}, constructedGait(5, 0.6, 0.0)));
  TakeAnalysis excluded = take("p2/bad.bvh", "p2", {"walk"}, constructedGait(5, 0.6, 0.0));
  excluded.excluded = true;
  r.takes.push_back(excluded);
  return r;
}

bool same(double written, double read) {
  if (std::isnan(written)) return std::isnan(read);
  return std::abs(written - read) <= 5e-7;
}

TEST(GaitCsv, RoundTripsEveryStepTakeAndParticipantRow) {
  const AnalysisResult result = constructedResult();
  const GaitOverview overview = gaitOverview(result);
  ASSERT_EQ(overview.takes.size(), 3u);  // no mirror, no excluded take
  const std::string text = gaitCsv(overview);
  EXPECT_EQ(text.substr(0, text.find('\n')), gaitCsvHeader());
  const std::vector<GaitCsvRow> rows = readGaitCsv(text, "gait.csv");

  size_t at = 0;
  for (const GaitTakeReport& t : overview.takes) {
    for (const GaitStep& s : t.take->gait.steps) {
      ASSERT_LT(at, rows.size());
      const GaitCsvRow& row = rows[at++];
      SCOPED_TRACE(t.take->take.id + " step " + std::to_string(s.index));
      EXPECT_EQ(row.row, "step");
      EXPECT_EQ(row.take, t.take->take.id);
      EXPECT_EQ(row.participant, t.participant);
      EXPECT_EQ(row.action, t.action);
      EXPECT_EQ(row.step, s.index);
      EXPECT_EQ(row.foot, footName(s.foot));
      EXPECT_EQ(row.leadingFoot, footName(s.leadingFoot));
      EXPECT_EQ(row.startFrame, s.startFrame);
      EXPECT_EQ(row.endFrame, s.endFrame);
      EXPECT_TRUE(same(s.startS, row.startS));
      EXPECT_EQ(row.partial, gaitPartialText(s.partial));
      for (const GaitMeasureInfo& m : gaitMeasures()) {
        EXPECT_TRUE(same(gaitValue(s, m.measure), row.value(m.measure))) << m.key;
      }
      EXPECT_EQ(row.steps, -1);
      EXPECT_TRUE(
          same(t.take->gait.legLengthM > 0 ? t.take->gait.legLengthM : NAN, row.legLengthM));
      EXPECT_TRUE(same(t.take->gait.frameTimeS, row.frameTimeS));
    }
    ASSERT_LT(at, rows.size());
    const GaitCsvRow& row = rows[at++];
    EXPECT_EQ(row.row, "take");
    EXPECT_EQ(row.take, t.take->take.id);
    EXPECT_EQ(row.steps, t.summary.steps);
    EXPECT_EQ(row.completeSteps, t.summary.completeSteps);
    for (const GaitMeasureInfo& m : gaitMeasures()) {
      const GaitStat& st = t.summary.stat(m.measure);
      EXPECT_TRUE(same(st.mean, row.value(m.measure))) << m.key;
      EXPECT_TRUE(same(st.sd, row.sd[static_cast<size_t>(m.measure)])) << m.key;
      EXPECT_TRUE(same(st.cvPct, row.cvPct[static_cast<size_t>(m.measure)])) << m.key;
    }
    EXPECT_TRUE(same(t.summary.froude, row.froude));
    EXPECT_TRUE(same(t.summary.stepLength.indexPct, row.siStepLengthPct));
    EXPECT_EQ(row.takes, 1);
    std::string flags;
    for (const GaitFlag& f : t.flags) flags += (flags.empty() ? "" : "; ") + gaitFlagText(f);
    EXPECT_EQ(row.flags, flags);
  }
  // One participant row per participant and steady action: p1 walk (two takes pooled).
  ASSERT_EQ(rows.size(), at + 1);
  const GaitCsvRow& p = rows[at];
  EXPECT_EQ(p.row, "participant");
  EXPECT_EQ(p.take, "");
  EXPECT_EQ(p.participant, "p1");
  EXPECT_EQ(p.action, "walk");
  EXPECT_EQ(p.takes, 2);
  EXPECT_EQ(p.completeSteps, 6 + 4);
  EXPECT_TRUE(same(overview.participants[0].summary.stat(GaitMeasure::StepLength).mean,
                   p.value(GaitMeasure::StepLength)));
  EXPECT_NEAR(p.value(GaitMeasure::StepLength), (6 * 0.70 + 4 * 0.50) / 10, 1e-6);
  // The short steps of the second take are flagged (0.50 m, below 0.60 m), and said so.
  bool found = false;
  for (const GaitCsvRow& r : rows) {
    if (r.row != "take" || r.take != "p1/walk, \"b\".bvh") continue;
    found = true;
    EXPECT_NE(r.flags.find("step length 0.50 m"), std::string::npos) << r.flags;
  }
  EXPECT_TRUE(found);
}

TEST(GaitCsv, IsPartOfTheAnalysisOutputSet) {
  const AnalysisResult result = constructedResult();
  const std::vector<OutputFile> files =
      analysisOutputFiles("out", result, gaitOverview(result), {});
  std::vector<std::string> names;
  for (const OutputFile& f : files) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"lookup.json", "steps.csv", "graphs.csv", "gait.csv",
                                             "report.md"}));
  const std::string report = reportMarkdown(result, gaitOverview(result), {});
  const size_t gait = report.find("## Gait\n");
  ASSERT_NE(gait, std::string::npos);
  const std::string section = report.substr(gait, report.find("\n## ", gait + 1) - gait);
  EXPECT_NE(section.find("| p1 | walk | 2 | 10 |"), std::string::npos) << section;
  EXPECT_NE(section.find("60.0 fps"), std::string::npos) << section;
  EXPECT_NE(section.find("**p1/walk, \"b\".bvh** (walk; mean speed 0.91 m/s, Froude 0.09"),
            std::string::npos)
      << section;
}

// "Takes to check" lists a take's gait flags that its speed does not explain, and a marker
// take's lab events without a detected one; the lab events get their own section.
TEST(GaitCsv, GaitFlagsAndUnmatchedLabEventsAreTakesToCheck) {
  AnalysisResult result = constructedResult();
  GaitOverview overview = gaitOverview(result);
  bool flagged = false;
  for (GaitTakeReport& t : overview.takes) {
    for (GaitFlag& f : t.flags) {
      f.explainedBySpeed = false;  // as if the take walked at a self-selected speed
      flagged = true;
    }
  }
  ASSERT_TRUE(flagged);
  auto checks = [](const std::string& report) {
    const size_t at = report.find("## Takes to check\n");
    return report.substr(at, report.find("\n## ", at + 1) - at);
  };
  std::string section = checks(reportMarkdown(result, overview, {}));
  const size_t line = section.find("- **p1/walk, \"b\".bvh**: ");
  ASSERT_NE(line, std::string::npos) << section;
  EXPECT_NE(section.substr(line, section.find('\n', line) - line).find("gait: step length 0.50 m"),
            std::string::npos)
      << section;
  // Explained by its speed: not a take to check (the Gait section says so).
  section = checks(reportMarkdown(result, gaitOverview(result), {}));
  EXPECT_EQ(section.find("gait: "), std::string::npos) << section;
  // A marker take with a lab event the detector did not find.
  TakeAnalysis& marker = result.takes.front();
  marker.markerTake = true;
  marker.markerSet = "Plug-in Gait";
  EventOffset missed;
  missed.label = "Foot Strike";
  marker.labEvents.events = {missed};
  marker.labEvents.all.events = marker.labEvents.strikes.events = 1;
  const std::string report = reportMarkdown(result, gaitOverview(result), {});
  EXPECT_NE(checks(report).find("1 lab event without a detected one within 200 ms"),
            std::string::npos)
      << checks(report);
  EXPECT_NE(report.find("## Lab events against detection"), std::string::npos);
  EXPECT_NE(report.find("| Plug-in Gait | 1 | - | - | 1 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| marker takes (C3D: in the graphs, no synthesis clips) | 1 |"),
            std::string::npos);
}

TEST(GaitCsv, MalformedFilesAreRefusedWithTheLine) {
  const std::string good = gaitCsv(gaitOverview(constructedResult()));
  const std::string header = gaitCsvHeader() + "\n";
  auto error = [](const std::string& text) -> std::string {
    try {
      readGaitCsv(text, "g.csv");
    } catch (const ParseError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(error(""), "g.csv: empty file (expected the gait.csv header)");
  EXPECT_NE(error("take,step\n").find("g.csv:1: not a gait.csv header"), std::string::npos);
  EXPECT_NE(error(header + "step,a\n").find("g.csv:2: 2 fields (expected"), std::string::npos);
  // A row of the right width with a bad kind, a bad number, a bad count.
  const std::string row =
      good.substr(header.size(), good.find('\n', header.size()) - header.size());
  const std::string rest = row.substr(row.find(','));
  EXPECT_NE(error(header + "stride" + rest + "\n").find("g.csv:2: row 'stride' (expected step"),
            std::string::npos);
  std::string badNumber = row;
  const size_t startS = badNumber.find(",0.333333,");
  ASSERT_NE(startS, std::string::npos) << row;
  badNumber.replace(startS, 10, ",0.33x,");
  EXPECT_NE(error(header + "\n" + badNumber + "\n")
                .find("g.csv:3: column start_s: '0.33x' is not a number"),
            std::string::npos)
      << error(header + "\n" + badNumber + "\n");
  EXPECT_NE(error(header + "step,\"open\n").find("g.csv:2: unterminated quoted field"),
            std::string::npos);
  // CRLF line ends read like LF.
  std::string crlf;
  for (char c : good) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  EXPECT_EQ(readGaitCsv(crlf, "g.csv").size(), readGaitCsv(good, "g.csv").size());
}

}  // namespace
}  // namespace stepgraph::io
