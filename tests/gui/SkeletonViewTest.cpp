// The skeleton view on the shared CMU take 127_04 (../shared/mocap): frame-exact playback,
// contacts, timeline mapping between frame rates, frame sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "GuiScenes.h"
#include "GuiTestSupport.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/MarkerCloud.h"
#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/Resample.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SkeletonView.h"

namespace stepgraph::views {
namespace {

namespace fs = std::filesystem;

const test::LoadedTake& take() {
  static const test::LoadedTake loaded = test::loadWalkRunTake();
  return loaded;
}

TEST(SkeletonView, ShowsTheMotionsPosesWithTheOffset) {
  STEPGRAPH_REQUIRE_MOCAP();
  SkeletonView view;
  CharacterStyle style;
  style.offsetM = Eigen::Vector3d(0.5, 0.0, -2.0);
  view.addCharacter(take().motion, style);
  view.setFrame(123);
  const Pose pose = computePose(take().motion, 123);
  for (int j = 0; j < take().motion.jointCount(); ++j) {
    const Eigen::Vector3d expected = pose.positionsM[static_cast<size_t>(j)] + style.offsetM;
    // Rotations are stored in floats (docs/method.md, "How motion is stored"): the view's
    // matrix chain and the pose's quaternion chain round them apart by about 1e-7 m.
    EXPECT_LT((view.jointPositionM(0, j) - expected).norm(), 1e-6) << "joint " << j;
  }
  EXPECT_EQ(view.frameCount(), take().motion.frameCount());
  view.setFrame(100000);
  EXPECT_EQ(view.frame(), view.frameCount() - 1);
  view.setFrame(-4);
  EXPECT_EQ(view.frame(), 0);
}

// Two takes captured metres apart: aligned, the second starts where the first does (one lane
// over when lanes are on) and keeps its own path relative to that start.
TEST(SkeletonView, AlignStartsMovesLaterCharactersToTheFirstStart) {
  STEPGRAPH_REQUIRE_MOCAP();
  const test::LoadedTake other = test::loadSteadyWalkTake();
  const Eigen::Vector3d firstStart = computePose(take().motion, 0).positionsM[0];
  const Eigen::Vector3d otherStart = computePose(other.motion, 0).positionsM[0];
  const auto horizontal = [](const Eigen::Vector3d& v) { return Eigen::Vector2d(v.x(), v.z()); };
  ASSERT_GT((horizontal(firstStart) - horizontal(otherStart)).norm(), 0.5)
      << "the two takes must start apart for this test to mean anything";

  SkeletonView view;
  view.addCharacter(take().motion);
  view.addCharacter(other.motion);
  view.setFrame(0);
  EXPECT_LT((view.jointPositionM(1, 0) - otherStart).norm(), 1e-9) << "unaligned: as captured";

  SkeletonViewOptions options;
  options.alignStarts = true;
  view.setOptions(options);
  view.setFrame(0);
  EXPECT_LT((horizontal(view.jointPositionM(1, 0)) - horizontal(view.jointPositionM(0, 0))).norm(),
            1e-9);
  // Later frames keep the take's own path, turned about the vertical onto the first one's
  // heading: the distance travelled is the same, and both set off the same way.
  view.setFrame(400);
  const Eigen::Vector3d travelled =
      computePose(other.motion, view.characterFrame(1, 400)).positionsM[0] - otherStart;
  const Eigen::Vector3d shown = view.jointPositionM(1, 0);
  const Eigen::Vector3d firstShown = view.jointPositionM(0, 0);
  view.setFrame(0);
  const Eigen::Vector2d otherPath = horizontal(shown - view.jointPositionM(1, 0));
  EXPECT_NEAR(otherPath.norm(), horizontal(travelled).norm(), 1e-9);
  EXPECT_NEAR(shown.y() - view.jointPositionM(1, 0).y(), travelled.y(), 1e-9);
  const Eigen::Vector2d firstPath = horizontal(firstShown - view.jointPositionM(0, 0));
  ASSERT_GT(firstPath.norm(), 0.5);
  ASSERT_GT(otherPath.norm(), 0.5);
  EXPECT_GT(firstPath.normalized().dot(otherPath.normalized()), 0.9)
      << "after alignment both walk the same way";

  options.laneSpacingM = 1.0;
  view.setOptions(options);
  view.setFrame(0);
  EXPECT_NEAR(
      (horizontal(view.jointPositionM(1, 0)) - horizontal(view.jointPositionM(0, 0))).norm(), 1.0,
      1e-9);
}

TEST(SkeletonView, ContactsFollowTheFlags) {
  STEPGRAPH_REQUIRE_MOCAP();
  SkeletonView view;
  const int c = view.addCharacter(take().motion);
  view.setContacts(c, take().steps.contacts);
  int both = 0, none = 0;
  for (int f = 0; f < view.frameCount(); f += 7) {
    view.setFrame(f);
    EXPECT_EQ(view.footInContact(c, Foot::Left),
              take().steps.contacts.left[static_cast<size_t>(f)] != 0);
    EXPECT_EQ(view.footInContact(c, Foot::Right),
              take().steps.contacts.right[static_cast<size_t>(f)] != 0);
    both += view.footInContact(c, Foot::Left) && view.footInContact(c, Foot::Right);
    none += !view.footInContact(c, Foot::Left) && !view.footInContact(c, Foot::Right);
  }
  EXPECT_GT(both, 0) << "standing and walking have double support";
  EXPECT_GT(none, 0) << "running has flight phases";
  FootContacts wrong = take().steps.contacts;
  wrong.left.pop_back();
  EXPECT_THROW(view.setContacts(c, wrong), std::invalid_argument);
}

TEST(SkeletonView, TimelineMapsFrameRates) {
  STEPGRAPH_REQUIRE_MOCAP();
  SkeletonView view;
  view.addCharacter(take().motion);  // 120 Hz
  const Motion at60 = resample(take().motion, 1.0 / 60.0);
  view.addCharacter(at60);
  EXPECT_DOUBLE_EQ(view.frameTimeS(), take().motion.frameTimeS());
  EXPECT_EQ(view.characterFrame(1, 240), 120);
  EXPECT_EQ(view.characterFrame(1, 242), 121);
  EXPECT_EQ(view.characterFrame(1, 100000), at60.frameCount() - 1);
  view.setFrame(240);
  EXPECT_LT((view.jointPositionM(0, 0) - view.jointPositionM(1, 0)).norm(), 1e-6);
}

TEST(SkeletonView, FrameIsExactWhateverCameBefore) {
  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_DISPLAY();
  SkeletonView view;
  const int c = view.addCharacter(take().motion);
  view.setContacts(c, take().steps.contacts);
  ExportOptions options;
  options.size = {400, 260};
  options.multiSamples = 0;
  view.setFrame(200);
  const auto direct = renderImage(view, options);
  const Eigen::Vector3d focal = view.focalPointM();
  view.setFrame(420);
  const auto elsewhere = renderImage(view, options);
  view.setFrame(10);
  view.setFrame(200);
  const auto again = renderImage(view, options);
  EXPECT_LT((view.focalPointM() - focal).norm(), 1e-12);
  EXPECT_EQ(test::compareImages(again, direct).error, 0.0);
  EXPECT_GT(test::compareImages(elsewhere, direct).error, 1.0) << "frames must differ";
}

TEST(SkeletonView, FrameSequenceWritesTheRange) {
  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_DISPLAY();
  const fs::path dir = test::tempDir() / "frames";
  SkeletonView view;
  view.addCharacter(take().motion);
  view.setFrame(77);
  ExportOptions options;
  options.size = {320, 200};
  const auto files = exportFrameSequence(view, dir, FrameRange{100, 130, 15}, options);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "frame_000100.png");
  EXPECT_EQ(files[2].filename(), "frame_000130.png");
  for (const auto& f : files) {
    const auto image = test::readPng(f);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], 320);
    EXPECT_EQ(dims[1], 200);
  }
  EXPECT_EQ(view.frame(), 77) << "the sequence restores the view's frame";
  // To the end: last < 0.
  const auto tail =
      exportFrameSequence(view, dir, FrameRange{view.frameCount() - 3, -1, 1}, options);
  EXPECT_EQ(tail.size(), 3u);
  EXPECT_THROW(exportFrameSequence(view, dir, FrameRange{view.frameCount() + 5, -1, 1}, options),
               std::invalid_argument);
  int stopped = 0;
  const auto early = exportFrameSequence(view, dir, FrameRange{0, 50, 1}, options,
                                         [&](int done, int) { return ++stopped, done < 2; });
  EXPECT_EQ(early.size(), 2u);
}

TEST(SkeletonView, ChartFormatsAreRefused) {
  STEPGRAPH_REQUIRE_MOCAP();
  SkeletonView view;
  view.addCharacter(take().motion);
  EXPECT_THROW(exportFigure(view, test::tempDir() / "x.svg", ExportOptions{}),
               std::invalid_argument);
}

// A lab capture (constructed: Plug-in Gait pelvis and feet, an ankle, C7 with a gap): its
// markers are drawn, not bones; a gap is not drawn, nor a link to it; links go with the option.
TEST(SkeletonView, MarkersAreDrawnWhereTheyAreValid) {
  const std::vector<std::string> labels = {"LASI", "RASI", "LPSI", "RPSI", "LHEE",
                                           "LTOE", "LANK", "RHEE", "RTOE", "C7"};
  std::vector<PointTrack> points;
  for (const std::string& l : labels) {
    PointTrack p;
    p.label = p.name = l;
    points.push_back(p);
  }
  const int frames = 40;
  MarkerTake take(points, 0.01, frames, 1);
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < take.pointCount(); ++i) {
      const std::string& n = labels[static_cast<size_t>(i)];
      const double z = n.size() == 4 && n[2] == 'S' ? 0.95 : n == "C7" ? 1.4 : 0.04;
      const bool gap = (n == "C7" || n == "LANK") && f >= 10 && f < 20;
      take.setSample(f, i, {0.01 * f + 0.002 * i, n[0] == 'L' ? 0.1 : -0.1, z}, !gap,
                     gap ? -1.0f : 0.0f);
    }
  }
  const Motion motion = markerMotion(take);
  SourceFrames same;  // the analysis at the file's own rate
  same.firstFileFrame = motion.source().fileFrameOffset;
  same.loadedFrameCount = same.analysisFrameCount = motion.frameCount();
  same.fileFrameTimeS = same.analysisFrameTimeS = motion.frameTimeS();
  const MarkerCloud cloud =
      markerCloud(*motion.source().markers, same, motion.source().fileUp, std::nullopt);
  ASSERT_EQ(cloud.frames, motion.frameCount());

  SkeletonView view;
  view.addCharacter(motion);
  MarkerCloud shorter = cloud;
  shorter.frames -= 1;
  EXPECT_THROW(view.setMarkers(0, shorter), std::invalid_argument);
  view.setMarkers(0, cloud);
  view.setFrame(5);
  EXPECT_EQ(view.markerPointCount(0), 10);
  // Pelvis loop 4, left foot ANK-HEE, HEE-TOE, TOE-ANK, right HEE-TOE: 8.
  EXPECT_EQ(view.markerLinkCount(0), 8);
  for (int i = 0; i < view.markerPointCount(0); ++i) {
    const Eigen::Vector3d p = view.drawnMarkerM(0, i);
    bool isMarker = false;
    for (int m = 0; m < cloud.markerCount(); ++m)
      isMarker |= (cloud.position(5, m) - p).norm() < 1e-9;
    EXPECT_TRUE(isMarker) << "drawn point " << i << " is no marker of the frame";
  }
  view.setFrame(15);  // C7 and LANK in their gap: neither drawn, nor LANK's two links
  EXPECT_EQ(view.markerPointCount(0), 8);
  EXPECT_EQ(view.markerLinkCount(0), 6);
  for (int i = 0; i < view.markerPointCount(0); ++i)
    EXPECT_GT(view.drawnMarkerM(0, i).norm(), 0.1) << "a gap drawn at the origin";
  SkeletonViewOptions options = view.options();
  options.showMarkerLinks = false;
  view.setOptions(options);
  view.setFrame(5);
  EXPECT_EQ(view.markerLinkCount(0), 0);
  EXPECT_EQ(view.markerPointCount(0), 10);
}

}  // namespace
}  // namespace stepgraph::views
