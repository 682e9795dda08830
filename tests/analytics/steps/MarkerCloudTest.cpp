// A marker take's markers at the analysed frames (MarkerCloud.h) on a constructed take: every
// marker and no model output, the roles the set resolved, gaps flagged and never given a
// position, the stored frame nearest each analysis frame, the model's axes, the mirrored copy,
// and the links of the shipped sets' chains.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "stepgraph/analytics/MarkerCloud.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/UpAxis.h"

namespace stepgraph {
namespace {

const std::vector<std::string> kLabels = {"LASI", "RASI", "LPSI", "RPSI", "LHEE",       "LTOE",
                                          "LANK", "RHEE", "RTOE", "C7",   "LKneeAngles"};

// 100 Hz, Z up (file axes), walking along +X at 1 m/s; every marker's position says which
// marker and frame it is (x = frame / 100 + index / 1000), so a mapped frame can be read back.
MarkerTake constructedTake(int frames = 50) {
  std::vector<PointTrack> points;
  for (const std::string& l : kLabels) {
    PointTrack p;
    p.label = p.name = l;
    if (l == "LKneeAngles") p.kind = PointKind::Angle;
    points.push_back(p);
  }
  MarkerTake take(points, 0.01, frames, 1);
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < take.pointCount(); ++i) {
      const std::string& n = kLabels[static_cast<size_t>(i)];
      const double height = n.find("AS") != std::string::npos || n.find("PS") != std::string::npos
                                ? 0.95
                            : n == "C7" ? 1.4
                                        : 0.04;
      const Eigen::Vector3d p(0.01 * f + 0.001 * i, n[0] == 'L' ? 0.1 : -0.1, height);
      take.setSample(f, i, p, true, 0.0f);
    }
  }
  return take;
}

// The analysis frames of a loaded 100 Hz marker motion resampled to 60 fps.
SourceFrames sixtyFps(const Motion& loaded) {
  SourceFrames s;
  s.firstFileFrame = loaded.source().fileFrameOffset;
  s.loadedFrameCount = loaded.frameCount();
  s.fileFrameTimeS = loaded.frameTimeS();
  s.analysisFrameTimeS = 1.0 / 60.0;
  s.analysisFrameCount =
      static_cast<int>(std::floor(loaded.durationS() / s.analysisFrameTimeS + 1e-9)) + 1;
  return s;
}

int indexOf(const MarkerCloud& cloud, const std::string& name) {
  return static_cast<int>(std::find(cloud.names.begin(), cloud.names.end(), name) -
                          cloud.names.begin());
}

TEST(MarkerCloud, HoldsEveryMarkerWithItsRoleAtTheNearestStoredFrame) {
  MarkerTake take = constructedTake();
  // A gap in C7 at stored frames 20-29 (not a role marker: nothing is cropped or bridged).
  for (int f = 20; f < 30; ++f) take.setSample(f, 9, Eigen::Vector3d::Zero(), false, -1.0f);
  const Motion motion = markerMotion(take);
  ASSERT_TRUE(motion.source().markers);
  ASSERT_TRUE(motion.source().markers->take);
  const SourceFrames frames = sixtyFps(motion);
  const MarkerCloud cloud =
      markerCloud(*motion.source().markers, frames, motion.source().fileUp, std::nullopt);
  // The markers, not the model output.
  ASSERT_EQ(cloud.markerCount(), 10);
  EXPECT_EQ(indexOf(cloud, "LKneeAngles"), cloud.markerCount());
  EXPECT_EQ(cloud.frames, frames.analysisFrameCount);
  const auto count = [&](MarkerRoleKind kind) {
    return std::count(cloud.roles.begin(), cloud.roles.end(), kind);
  };
  EXPECT_EQ(count(MarkerRoleKind::Pelvis), 4);
  EXPECT_EQ(count(MarkerRoleKind::LeftFoot), 2);  // LHEE, LTOE (LANK is no role)
  EXPECT_EQ(count(MarkerRoleKind::RightFoot), 2);
  EXPECT_EQ(cloud.roles[static_cast<size_t>(indexOf(cloud, "LANK"))], MarkerRoleKind::Other);
  const int c7 = indexOf(cloud, "C7");
  int gapFrames = 0;
  for (int f = 0; f < cloud.frames; ++f) {
    const int stored = static_cast<int>(std::lround(f * (1.0 / 60.0) / 0.01));
    const bool inGap = stored >= 20 && stored < 30;
    EXPECT_EQ(cloud.isValid(f, c7), !inGap) << "frame " << f;
    gapFrames += inGap ? 1 : 0;
    EXPECT_EQ(cloud.validCount(f), inGap ? 9 : 10);
    // The stored frame's sample, not an interpolation, turned +Y up: (x, y, z) -> (x, z, -y).
    const int lhee = indexOf(cloud, "LHEE");
    const Eigen::Vector3d want(0.01 * stored + 0.001 * 4, 0.04, -0.1);
    EXPECT_LT((cloud.position(f, lhee) - want).norm(), 1e-12) << "frame " << f;
  }
  EXPECT_GT(gapFrames, 0);
}

TEST(MarkerCloud, TheMirroredCopyIsReflectedWithItsFeetSwapped) {
  const Motion motion = markerMotion(constructedTake());
  const SourceFrames frames = sixtyFps(motion);
  const MarkerSource& source = *motion.source().markers;
  const MarkerCloud own = markerCloud(source, frames, motion.source().fileUp, std::nullopt);
  const MarkerCloud mirrored = markerCloud(source, frames, motion.source().fileUp, Axis::X);
  const int lhee = indexOf(own, "LHEE");
  EXPECT_EQ(own.roles[static_cast<size_t>(lhee)], MarkerRoleKind::LeftFoot);
  EXPECT_EQ(mirrored.roles[static_cast<size_t>(lhee)], MarkerRoleKind::RightFoot);
  EXPECT_EQ(mirrored.roles[0], MarkerRoleKind::Pelvis);
  for (int f = 0; f < own.frames; f += 7) {
    const Eigen::Vector3d a = own.position(f, lhee), b = mirrored.position(f, lhee);
    EXPECT_DOUBLE_EQ(b.x(), -a.x());
    EXPECT_DOUBLE_EQ(b.y(), a.y());
    EXPECT_DOUBLE_EQ(b.z(), a.z());
  }
}

TEST(MarkerCloud, LinksJoinTheSetsMarkersWhereTheTakeHasThem) {
  const MarkerTake take = constructedTake();
  const auto links = markerLinks(take);
  const auto linked = [&](const char* a, const char* b) {
    const int i = take.findPoint(a), j = take.findPoint(b);
    return std::find(links.begin(), links.end(), std::pair{std::min(i, j), std::max(i, j)}) !=
           links.end();
  };
  // The pelvis loop LASI-RASI-RPSI-LPSI.
  EXPECT_TRUE(linked("LASI", "RASI"));
  EXPECT_TRUE(linked("RASI", "RPSI"));
  EXPECT_TRUE(linked("RPSI", "LPSI"));
  EXPECT_TRUE(linked("LPSI", "LASI"));
  // The left foot ANK-HEE-TOE-ANK; the right has no RANK: only HEE-TOE.
  EXPECT_TRUE(linked("LANK", "LHEE"));
  EXPECT_TRUE(linked("LHEE", "LTOE"));
  EXPECT_TRUE(linked("LTOE", "LANK"));
  EXPECT_TRUE(linked("RHEE", "RTOE"));
  EXPECT_EQ(links.size(), 8u);
  // Nothing to a model output or a marker no chain names.
  for (const auto& [a, b] : links) {
    EXPECT_NE(take.point(a).name, "C7");
    EXPECT_NE(take.point(b).name, "LKneeAngles");
  }
  // No take, no cloud.
  MarkerSource empty;
  EXPECT_EQ(markerCloud(empty, sixtyFps(markerMotion(take)), {}, std::nullopt).markerCount(), 0);
}

}  // namespace
}  // namespace stepgraph
