// Marker takes as motions (MarkerMotion.h, MarkerSets.h) on constructed takes: the roles a preset
// or the config names, the marker skeleton giving back the markers' positions exactly, the up
// axis from the data, gaps bridged or reported, cropping, the participant, and the error that
// lists the labels found.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/UpAxis.h"

namespace stepgraph {
namespace {

// A standing-and-swaying body at 100 Hz in a lab with `up` vertical (file axes): pelvis markers
// 0.9-1.0 m up, heels 0.05 m, toes 0.03 m, walking along the first horizontal axis at 1 m/s.
MarkerTake constructedTake(const std::vector<std::string>& labels, Axis up, int frames = 100,
                           const std::string& subject = "") {
  std::vector<PointTrack> points;
  for (const std::string& l : labels) {
    PointTrack p;
    p.label = subject.empty() ? l : subject + ":" + l;
    p.name = l;
    p.subject = subject;
    points.push_back(p);
  }
  MarkerTake take(points, 0.01, frames, 705);
  if (!subject.empty()) take.subjects = {subject};
  const int u = static_cast<int>(up);
  const int along = (u + 1) % 3, across = (u + 2) % 3;
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < take.pointCount(); ++i) {
      const std::string& n = labels[static_cast<size_t>(i)];
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      const bool left = n[0] == 'L' || n[0] == 'l';
      p[across] = left ? 0.1 : -0.1;
      p[along] = 0.01 * f + (n.find("TOE") != std::string::npos ? 0.2 : 0.0) +
                 (n.find("PSI") != std::string::npos ? -0.1 : 0.0);
      p[u] = n.find("AS") != std::string::npos || n.find("PS") != std::string::npos ? 0.95
             : n.find("HEE") != std::string::npos                                   ? 0.05
                                                                                    : 0.03;
      p[u] += 0.001 * std::sin(0.3 * f + i);
      take.setSample(f, i, p, true, 0.0f);
    }
  }
  return take;
}

const std::vector<std::string> kPlugInGait = {"LASI", "RASI", "LPSI", "RPSI", "LHEE",
                                              "LTOE", "RHEE", "RTOE", "C7"};

TEST(MarkerSets, PresetsAreChosenByTheLabelsAFileHas) {
  EXPECT_EQ(resolveMarkerSet(constructedTake(kPlugInGait, Axis::Z)).preset, "Plug-in Gait");
  EXPECT_EQ(resolveMarkerSet(
                constructedTake({"LFWT", "RFWT", "LBWT", "RBWT", "LHEE", "LTOE", "RHEE", "RTOE"},
                                Axis::Z))
                .preset,
            "CMU");
  const MarkerTake q = constructedTake(
      {"L_IAS", "R_IAS", "L_IPS", "R_IPS", "L_FCC", "L_FM1", "L_FM5", "R_FCC", "R_FM1", "R_FM5"},
      Axis::Z);
  const ResolvedMarkerSet qs = resolveMarkerSet(q);
  EXPECT_EQ(qs.preset, "Qualisys");
  EXPECT_EQ(qs.leftToe.size(), 2u);  // the mean of the first and fifth metatarsal heads
  EXPECT_EQ(resolveMarkerSet(constructedTake({"LASI", "RASI", "LPSI", "RPSI", "LCAL", "LMT1",
                                              "LMT2", "RCAL", "RMT1", "RMT2"},
                                             Axis::Z))
                .preset,
            "OpenSim");
  EXPECT_EQ(resolveMarkerSet(
                constructedTake(
                    {"l asis", "r asis", "sacrum", "l heel", "l met", "r heel", "r met"}, Axis::Y))
                .preset,
            "BTS");
}

TEST(MarkerSets, AnUnknownSetIsAnErrorListingTheLabelsAndTheConfigNamesAnySet) {
  const MarkerTake take = constructedTake({"P1", "P2", "P3", "LH", "LT", "RH", "RT"}, Axis::Z);
  try {
    resolveMarkerSet(take);
    FAIL() << "no preset fits";
  } catch (const MarkerSetError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("markers found: P1, P2, P3, LH, LT, RH, RT"), std::string::npos) << what;
    EXPECT_NE(what.find("markers.left_heel"), std::string::npos) << what;
  }
  MarkerSetNames names;
  names.pelvis = "P1, P2,P3";
  names.leftHeel = "LH";
  names.leftToe = "LT";
  names.rightHeel = "RH";
  names.rightToe = "RT";
  const ResolvedMarkerSet set = resolveMarkerSet(take, names);
  EXPECT_EQ(set.preset, "config");
  EXPECT_EQ(set.pelvis, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(set.rightToe, std::vector<int>{6});
  names.rightToe = "RTX";
  EXPECT_THROW(resolveMarkerSet(take, names), MarkerSetError);
  // One role named, the others from a preset.
  MarkerSetNames one;
  one.leftToe = "C7";
  const ResolvedMarkerSet mixed = resolveMarkerSet(constructedTake(kPlugInGait, Axis::Z), one);
  EXPECT_EQ(mixed.preset, "Plug-in Gait and config");
  EXPECT_EQ(mixed.leftToe, std::vector<int>{8});
}

TEST(MarkerMotion, TheMarkerSkeletonGivesBackTheMarkersTurnedUp) {
  for (const Axis up : {Axis::Z, Axis::Y}) {
    const MarkerTake take = constructedTake(kPlugInGait, up, 100, "Matt");
    const Motion m = markerMotion(take);
    ASSERT_TRUE(m.source().markers);
    EXPECT_EQ(m.source().markers->preset, "Plug-in Gait");
    EXPECT_EQ(m.source().markers->subject, "Matt");
    EXPECT_EQ(m.source().fileUp.axis, up);
    EXPECT_EQ(m.source().upChoice, "detected");
    EXPECT_EQ(m.upAxis(), Axis::Y);
    ASSERT_EQ(m.frameCount(), 100);
    ASSERT_EQ(m.jointCount(), 5);
    const std::vector<Eigen::Vector3d> pos = computeAllPositions(m);
    for (int f : {0, 37, 99}) {
      const Eigen::Vector3d heel = toModelAxes(take.position(f, 4), m.source().fileUp);
      EXPECT_LT((pos[static_cast<size_t>(f * 5 + 1)] - heel).norm(), 1e-6);
      const Eigen::Vector3d toe = toModelAxes(take.position(f, 7), m.source().fileUp);
      EXPECT_LT((pos[static_cast<size_t>(f * 5 + 4)] - toe).norm(), 1e-6);
      Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();
      for (int p = 0; p < 4; ++p) pelvis += take.position(f, p);
      EXPECT_LT(
          (pos[static_cast<size_t>(f * 5)] - toModelAxes(pelvis / 4.0, m.source().fileUp)).norm(),
          1e-12);
      EXPECT_GT(pos[static_cast<size_t>(f * 5)].y(), 0.9);  // the pelvis is up
    }
    // The detector finds the feet by name, the heel joints as the heels themselves.
    const FootJoints feet = findFootJoints(m.skeleton());
    EXPECT_EQ(feet.leftAnkle, 1);
    EXPECT_EQ(feet.leftHeel, 1);
    EXPECT_EQ(feet.leftToe, 2);
    EXPECT_EQ(feet.rightHeel, 3);
    EXPECT_EQ(feet.rightToe, 4);
  }
}

TEST(MarkerMotion, ShortGapsAreBridgedLongOnesReportedAndTheEndsCropped) {
  MarkerTake take = constructedTake(kPlugInGait, Axis::Z, 200);
  const Eigen::Vector3d before = take.position(49, 4), after = take.position(55, 4);
  for (int f = 50; f < 55; ++f)
    take.setSample(f, 4, Eigen::Vector3d::Zero(), false, -1.0f);  // 0.05 s
  for (int f = 100; f < 130; ++f)
    take.setSample(f, 7, Eigen::Vector3d::Zero(), false, -1.0f);  // 0.3 s
  for (int f = 0; f < 10; ++f) take.setSample(f, 0, Eigen::Vector3d::Zero(), false, -1.0f);
  for (int f = 190; f < 200; ++f) take.setSample(f, 6, Eigen::Vector3d::Zero(), false, -1.0f);
  const Motion m = markerMotion(take);
  const MarkerSource& s = *m.source().markers;
  EXPECT_EQ(m.source().fileFrameOffset, 10);  // pelvis marker missing over frames 0-9
  EXPECT_EQ(m.frameCount(), 180);             // right heel missing over frames 190-199
  EXPECT_EQ(s.bridgedGaps, 1);
  ASSERT_EQ(s.gaps.size(), 1u);
  EXPECT_EQ(s.gaps[0].first, 100);
  EXPECT_EQ(s.gaps[0].last, 129);
  const std::vector<Eigen::Vector3d> pos = computeAllPositions(m);
  const Eigen::Vector3d mid =
      toModelAxes(before + (after - before) * (52.0 - 49.0) / 6.0, m.source().fileUp);
  EXPECT_LT((pos[static_cast<size_t>((52 - 10) * 5 + 1)] - mid).norm(), 1e-6);
  bool warned = false;
  for (const std::string& w : m.source().warnings)
    warned |= w.find("100..129") != std::string::npos;
  EXPECT_TRUE(warned);
  // A role never visible is an error naming it.
  MarkerTake blind = constructedTake(kPlugInGait, Axis::Z, 20);
  for (int f = 0; f < 20; ++f) blind.setSample(f, 5, Eigen::Vector3d::Zero(), false, -1.0f);
  try {
    markerMotion(blind);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("left toe markers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stepgraph
