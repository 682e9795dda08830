// The contact detector against an independent oracle: the heel and toe markers of the same
// performances. CMU 07_01 ("walk") and 07_12 ("brisk walk") exist as C3D marker files
// (../shared/c3d/cmu/07) and as the BVH skeletons the analysis reads (../shared/mocap/cmu_bvh/07);
// BVH frame k is C3D frame k - 1 after the BVH's T-pose frame 0. A heel strike is the heel
// marker's horizontal speed falling below a threshold (0.5 m/s), a toe-off the toe marker's
// rising above it. The detector runs as `stepgraph analyze` runs it (loaded, T-pose skipped,
// resampled to 60 fps, default StepConfig); its strikes and contact ends are compared in BVH
// file frames (120 Hz). docs/step-detection.md has the figures before and after the heel point.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/ContactEdits.h"
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/io/TakeLoad.h"

namespace stepgraph {
namespace {

// Per foot (0 left, 1 right): strikes and toe-offs in BVH file frames.
struct FootEvents {
  std::vector<int> strikes[2];
  std::vector<int> ends[2];
};

// The markers' events. Speeds by central differences over +-1 frame; a crossing counts only
// after (strike) or before (toe-off) 0.1 s on the other side, so the heel marker's bounce at
// impact (the 07_01 heels dip below and rise above 0.5 m/s again within 2-3 frames) is one
// strike. The CMU lab is Z-up (the markers are in the file's axes).
FootEvents markerOracle(const MarkerTake& take, double thresholdMps) {
  FootEvents out;
  const int n = take.frameCount();
  const int hold = static_cast<int>(std::lround(0.1 / take.frameTimeS()));
  auto horizontalSpeed = [&](int point) {
    std::vector<double> v(static_cast<size_t>(n), std::nan(""));
    for (int f = 1; f + 1 < n; ++f) {
      if (!take.valid(f - 1, point) || !take.valid(f + 1, point)) continue;
      Eigen::Vector3d d = take.position(f + 1, point) - take.position(f - 1, point);
      d.z() = 0.0;
      v[static_cast<size_t>(f)] = d.norm() / (2.0 * take.frameTimeS());
    }
    return v;
  };
  // Whether v stays on one side of the threshold over [from, to).
  auto all = [&](const std::vector<double>& v, int from, int to, bool above) {
    if (from < 0 || to > n) return false;
    for (int f = from; f < to; ++f) {
      const double s = v[static_cast<size_t>(f)];
      if (std::isnan(s) || (above ? s < thresholdMps : s >= thresholdMps)) return false;
    }
    return true;
  };
  const char* heels[2] = {"LHEE", "RHEE"};
  const char* toes[2] = {"LTOE", "RTOE"};
  for (int side = 0; side < 2; ++side) {
    const int heel = take.findPoint(heels[side]);
    const int toe = take.findPoint(toes[side]);
    EXPECT_GE(heel, 0);
    EXPECT_GE(toe, 0);
    if (heel < 0 || toe < 0) continue;
    const std::vector<double> hv = horizontalSpeed(heel);
    const std::vector<double> tv = horizontalSpeed(toe);
    for (int f = 1; f < n; ++f) {
      if (hv[static_cast<size_t>(f)] < thresholdMps && all(hv, f - hold, f, true))
        out.strikes[side].push_back(f + 1);  // C3D index f is BVH file frame f + 1
      if (tv[static_cast<size_t>(f)] >= thresholdMps && all(tv, f - hold, f, false) &&
          all(tv, f, f + hold, true))
        out.ends[side].push_back(f + 1);
    }
  }
  return out;
}

// The detector's strikes (first frames of contacts, except one running at the first frame)
// and contact ends (the first frame after a contact, except one running to the last), in BVH
// file frames, as `stepgraph analyze` detects them.
FootEvents detected(const std::string& bvh, const StepConfig& config) {
  TakeSource source;
  source.id = source.path = bvh;
  const TakeInput in = io::loadTake(source);
  const AnalysisOptions options;
  const Motion prepared = prepareMotion(in.motion, false, options);
  const SourceFrames frames = sourceFramesOf(in.motion, prepared);
  const TakeSteps steps = detectSteps(prepared, config);
  FootEvents out;
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    const int side = foot == Foot::Left ? 0 : 1;
    for (const ContactInterval& c : steps.contacts.intervals(foot)) {
      int first = 0, last = 0;
      frames.toFileRange(c.first, c.last, first, last);
      if (c.first > 0) out.strikes[side].push_back(first);
      if (c.last + 1 < prepared.frameCount()) out.ends[side].push_back(last + 1);
    }
  }
  return out;
}

struct Offsets {
  std::vector<int> strikes, ends;
  int unmatched = 0;
};

// Each oracle event against the detected event of the same foot nearest it (within 0.2 s).
void match(const std::vector<int>& oracle, const std::vector<int>& found, std::vector<int>& out,
           int& unmatched) {
  for (const int o : oracle) {
    int best = 0, bestDistance = 1 << 30;
    for (const int d : found) {
      if (std::abs(d - o) < bestDistance) {
        bestDistance = std::abs(d - o);
        best = d - o;
      }
    }
    if (bestDistance <= 24) {
      out.push_back(best);
    } else {
      ++unmatched;
    }
  }
}

Offsets compare(const std::string& take, double thresholdMps, const StepConfig& config) {
  const MarkerTake markers = io::readC3d(test::c3dDir() / "cmu/07" / (take + ".c3d"));
  const FootEvents oracle = markerOracle(markers, thresholdMps);
  const FootEvents found =
      detected((test::mocapDir() / "cmu_bvh/07" / (take + ".bvh")).string(), config);
  Offsets out;
  for (int side = 0; side < 2; ++side) {
    match(oracle.strikes[side], found.strikes[side], out.strikes, out.unmatched);
    match(oracle.ends[side], found.ends[side], out.ends, out.unmatched);
  }
  return out;
}

int medianAbs(std::vector<int> v) {
  for (int& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
int maxAbs(const std::vector<int>& v) {
  int m = 0;
  for (const int x : v) m = std::max(m, std::abs(x));
  return m;
}
std::string list(const std::vector<int>& v) {
  std::string s;
  for (const int x : v)
    s += (s.empty() ? "" : " ") + std::string(x > 0 ? "+" : "") + std::to_string(x);
  return s;
}

TEST(MarkerOracle, StrikesAndContactEndsOnTimeAgainstTheHeelAndToeMarkers) {
  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_C3D();
  const StepConfig config;
  std::vector<int> strikes, ends;
  for (const std::string take : {"07_01", "07_12"}) {
    const Offsets o = compare(take, 0.5, config);
    EXPECT_EQ(o.unmatched, 0) << take;
    std::cout << "  " << take << " strikes (detected - markers, 120 Hz frames): " << list(o.strikes)
              << "; contact ends: " << list(o.ends) << "\n";
    strikes.insert(strikes.end(), o.strikes.begin(), o.strikes.end());
    ends.insert(ends.end(), o.ends.begin(), o.ends.end());
  }
  ASSERT_EQ(strikes.size(), 9u);  // 4 strikes in 07_01, 5 in 07_12
  ASSERT_GE(ends.size(), 8u);
  std::vector<int> sortedStrikes = strikes, sortedEnds = ends;
  std::sort(sortedStrikes.begin(), sortedStrikes.end());
  std::sort(sortedEnds.begin(), sortedEnds.end());
  std::cout << "  strikes: median " << sortedStrikes[sortedStrikes.size() / 2]
            << ", median |offset| " << medianAbs(strikes) << ", max " << maxAbs(strikes)
            << "; contact ends: median " << sortedEnds[sortedEnds.size() / 2]
            << ", median |offset| " << medianAbs(ends) << ", max " << maxAbs(ends) << "\n";
  EXPECT_LE(medianAbs(strikes), 1);
  EXPECT_LE(maxAbs(strikes), 3);
  EXPECT_LE(maxAbs(ends), 2);
}

// The heel's place is an anatomical estimate (ContactConfig::heelBackFraction, 0.4), not a
// fit to these two takes: anywhere from under the ankle to 0.6 of the ankle-toe distance behind
// it the strikes meet the same bounds.
TEST(MarkerOracle, StrikesOnTimeWhereverTheHeelIsPlausiblyPlaced) {
  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_C3D();
  for (const double fraction : {0.0, 0.2, 0.4, 0.6}) {
    StepConfig config;
    config.contact.heelBackFraction = fraction;
    std::vector<int> strikes, ends;
    for (const std::string take : {"07_01", "07_12"}) {
      const Offsets o = compare(take, 0.5, config);
      strikes.insert(strikes.end(), o.strikes.begin(), o.strikes.end());
      ends.insert(ends.end(), o.ends.begin(), o.ends.end());
    }
    std::sort(strikes.begin(), strikes.end());
    std::cout << "  heel_back_fraction " << fraction << ": strikes " << list(strikes) << "\n";
    ASSERT_EQ(strikes.size(), 9u) << fraction;
    EXPECT_LE(medianAbs(strikes), 1) << fraction;
    EXPECT_LE(maxAbs(strikes), 3) << fraction;
    EXPECT_LE(maxAbs(ends), 2) << fraction;
  }
}

// The finding, reproduced with the detector as it was (ankle or toe, no heel point):
// strikes late by a median of 3 frames (+1 to +8, never early) over the 9 strikes, contact ends
// on time (median 0, at most 2).
TEST(MarkerOracle, WithoutTheHeelPointStrikesAreLate) {
  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_C3D();
  StepConfig config;
  config.contact.joints = ContactJoints::AnkleOrToe;
  std::vector<int> strikes, ends;
  for (const std::string take : {"07_01", "07_12"}) {
    const Offsets o = compare(take, 0.5, config);
    strikes.insert(strikes.end(), o.strikes.begin(), o.strikes.end());
    ends.insert(ends.end(), o.ends.begin(), o.ends.end());
  }
  ASSERT_EQ(strikes.size(), 9u);
  std::sort(strikes.begin(), strikes.end());
  std::sort(ends.begin(), ends.end());
  std::cout << "  ankle_or_toe strikes: " << list(strikes) << "; contact ends: " << list(ends)
            << "\n";
  EXPECT_EQ(ends[ends.size() / 2], 0);
  EXPECT_EQ(strikes[4], 3);
  EXPECT_EQ(strikes.front(), 1);
  EXPECT_EQ(strikes.back(), 8);
  EXPECT_LE(maxAbs(ends), 2);
}

// The oracle's threshold is a convention: a lower one finds the markers' strikes later (the
// heel slows further), a higher one earlier. The detector before the heel point was late at
// every threshold from 0.3 to 1.0 m/s; with it, the signed median offset runs from early (-2
// frames at 0.3 m/s) through 0 (0.5-0.6 m/s) to late (+2 at 0.9-1.0 m/s): it is on time at the
// threshold that marks the heel landing, not late at all of them. Printed for
// docs/step-detection.md.
TEST(MarkerOracle, ThresholdSweep) {
  STEPGRAPH_REQUIRE_MOCAP();
  STEPGRAPH_REQUIRE_C3D();
  StepConfig before;
  before.contact.joints = ContactJoints::AnkleOrToe;
  for (const bool heel : {false, true}) {
    const StepConfig config = heel ? StepConfig{} : before;
    std::cout << "  " << contactJointsName(config.contact.joints) << "\n";
    for (int t = 3; t <= 10; ++t) {
      const double threshold = t / 10.0;
      std::vector<int> strikes, ends;
      for (const std::string take : {"07_01", "07_12"}) {
        const Offsets o = compare(take, threshold, config);
        strikes.insert(strikes.end(), o.strikes.begin(), o.strikes.end());
        ends.insert(ends.end(), o.ends.begin(), o.ends.end());
      }
      std::sort(strikes.begin(), strikes.end());
      std::sort(ends.begin(), ends.end());
      const int median = strikes.empty() ? 0 : strikes[strikes.size() / 2];
      const int endMedian = ends.empty() ? 0 : ends[ends.size() / 2];
      std::cout << "    " << threshold << " m/s: strikes " << list(strikes) << " (median " << median
                << ", max |.| " << maxAbs(strikes) << "); contact ends " << list(ends)
                << " (median " << endMedian << ", max |.| " << maxAbs(ends) << ")\n";
      EXPECT_EQ(strikes.size(), 9u) << threshold;
      if (heel) {
        EXPECT_LE(std::abs(median), 2) << threshold;
        EXPECT_LE(maxAbs(strikes), 5) << threshold;
      } else {
        EXPECT_GE(median, 2) << threshold;  // late, whatever the threshold
      }
    }
  }
}

}  // namespace
}  // namespace stepgraph
