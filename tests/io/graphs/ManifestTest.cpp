// Manifest parsing: columns by header name, synonyms, optional columns, ignored rows, and
// malformed rows reported with file:line while the rest still loads.
#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"
#include "stepgraph/io/Manifest.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

TEST(Manifest, ParsesRequiredAndOptionalColumnsInAnyOrder) {
  const std::string text =
      "actions\tnotes\tfile\tsubject\tframe_time_s\tskip_frames\tunit_scale_m\tfirst_frame\t"
      "last_frame\trepetition\n"
      "walk>run\tanything\ta/walk_run.bvh\ts01\t0.0083333\t2\t0.01\t10\t500\t3\n"
      "Run > STOP > run\t\tb.amc\ts02\t\t\t\t\t\t\n"
      "skeleton\t\tb.asf\t\t\t\t\t\t\t\n"
      "\n"
      "# a comment\n"
      "doc\t\tREADME.md\t\t\t\t\t\t\t\n";
  const Manifest m = parseManifest(text, "M.tsv");
  EXPECT_TRUE(m.errors.empty()) << m.errors.front().text();
  EXPECT_EQ(m.ignoredRows, 2);
  ASSERT_EQ(m.rows.size(), 2u);
  const ManifestRow& r = m.rows[0];
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.file, "a/walk_run.bvh");
  EXPECT_EQ(r.id, "a/walk_run.bvh");
  EXPECT_EQ(r.actions, (std::vector<std::string>{"walk", "run"}));
  EXPECT_EQ(r.participant, "s01");  // subject is a synonym
  ASSERT_TRUE(r.frameTimeS);
  EXPECT_DOUBLE_EQ(*r.frameTimeS, 0.0083333);
  EXPECT_EQ(r.skipFrames.value_or(-1), 2);
  EXPECT_DOUBLE_EQ(r.unitScaleM.value_or(0.0), 0.01);
  EXPECT_EQ(r.firstFrame.value_or(-1), 10);
  EXPECT_EQ(r.lastFrame.value_or(-1), 500);
  EXPECT_EQ(r.repetition, "3");
  const ManifestRow& s = m.rows[1];
  EXPECT_EQ(s.line, 3);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"run", "stop", "run"}));
  EXPECT_FALSE(s.frameTimeS);
  EXPECT_FALSE(s.skipFrames);  // absent: anomaly frames are skipped automatically
  EXPECT_FALSE(s.firstFrame);
}

TEST(Manifest, ParticipantWinsOverSubjectAndCrLfIsAccepted) {
  const Manifest m = parseManifest(
      "\xEF\xBB\xBF"
      "file\tactions\tsubject\tparticipant\r\nx.bvh\twalk\tS\tP\r\n",
      "M");
  ASSERT_EQ(m.rows.size(), 1u);
  EXPECT_EQ(m.rows[0].participant, "P");
  EXPECT_EQ(m.rows[0].actions, std::vector<std::string>{"walk"});
}

TEST(Manifest, BadRowsGiveFileLineErrorsAndTheRestLoads) {
  const std::string text =
      "file\tactions\tframe_time_s\tskip_frames\tfirst_frame\tlast_frame\n"
      "ok1.bvh\twalk\t\t\t\t\n"
      "\twalk\t\t\t\t\n"                      // 3: empty file
      "bad_actions.bvh\twalk>>run\t\t\t\t\n"  // 4: empty phase
      "bad_ft.bvh\twalk\tfast\t\t\t\n"        // 5: not a number
      "neg_ft.bvh\twalk\t-0.01\t\t\t\n"       // 6: not a frame time
      "skip.bvh\twalk\t\t1.5\t\t\n"           // 7: not a whole number
      "range.bvh\twalk\t\t\t50\t10\n"         // 8: first after last
      "cells.bvh\twalk\t\t\t\t\textra\n"      // 9: too many cells
      "ok1.bvh\twalk\t\t\t\t\n"               // 10: duplicate
      "ok2.bvh\twalk>walk\t\t\t\t\n"          // 11: repeated phase
      "noact.bvh\t\t\t\t\t\n"                 // 12: empty actions
      "ok3.bvh\trun>stop\n";                  // 13: fewer cells is fine
  const Manifest m = parseManifest(text, "data/MANIFEST.tsv");
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0].file, "ok1.bvh");
  EXPECT_EQ(m.rows[1].file, "ok3.bvh");
  ASSERT_EQ(m.errors.size(), 10u);
  const std::pair<int, const char*> expected[] = {
      {3, "empty file cell"},
      {4, "empty phase"},
      {5, "'fast' is not a number"},
      {6, "is not a frame time"},
      {7, "not a whole number"},
      {8, "first_frame 50 is after last_frame 10"},
      {9, "7 tab-separated cells, the header has 6"},
      {10, "duplicate take ok1.bvh (first listed on line 2"},
      {11, "repeats phase 'walk'"},
      {12, "empty actions"},
  };
  for (size_t i = 0; i < m.errors.size(); ++i) {
    EXPECT_EQ(m.errors[i].file, "data/MANIFEST.tsv");
    EXPECT_EQ(m.errors[i].line, expected[i].first) << m.errors[i].text();
    EXPECT_NE(m.errors[i].message.find(expected[i].second), std::string::npos)
        << m.errors[i].text();
    EXPECT_EQ(m.errors[i].text().rfind(
                  "data/MANIFEST.tsv:" + std::to_string(expected[i].first) + ": ", 0),
              0u);
  }
}

TEST(Manifest, RepeatedFilesNeedARepetitionOrARange) {
  const Manifest m = parseManifest(
      "file\tactions\trepetition\tfirst_frame\tlast_frame\n"
      "a.bvh\twalk>run\t\t\t\n"
      "a.bvh\twalk>run\t2\t\t\n"
      "a.bvh\twalk>run\t\t100\t200\n",
      "M");
  EXPECT_TRUE(m.errors.empty());
  ASSERT_EQ(m.rows.size(), 3u);
  EXPECT_EQ(m.rows[0].id, "a.bvh");
  EXPECT_EQ(m.rows[1].id, "a.bvh@rep2");
  EXPECT_EQ(m.rows[2].id, "a.bvh@100-200");
}

TEST(Manifest, UnusableHeadersThrowWithTheLine) {
  try {
    parseManifest("path\tactions\nx.bvh\twalk\n", "M.tsv");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.message().find("no 'file' column"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseManifest("", "M.tsv"), ParseError);
  EXPECT_THROW(parseManifest("# only a comment\n\n", "M.tsv"), ParseError);
  EXPECT_THROW(parseManifest("file\tactions\tfile\n", "M.tsv"), ParseError);
}

TEST(Manifest, ActionsCell) {
  EXPECT_EQ(parseActions("stand>walk>run"), (std::vector<std::string>{"stand", "walk", "run"}));
  EXPECT_EQ(parseActions(" stairs_up > stairs_down "),
            (std::vector<std::string>{"stairs_up", "stairs_down"}));
  EXPECT_THROW(parseActions(""), std::invalid_argument);
  EXPECT_THROW(parseActions("walk>"), std::invalid_argument);
  EXPECT_THROW(parseActions("walk,run"), std::invalid_argument);
}

}  // namespace
}  // namespace stepgraph::io
