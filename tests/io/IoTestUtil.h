#pragma once
// Shared helpers of the io tests: error expectations and pose comparisons.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io::test {

/// Runs `load`, expects a ParseError at `line` whose message contains `fragment`; returns the
/// full what() for further checks.
inline std::string expectParseError(const std::function<void()>& load, const std::string& file,
                                    int line, const std::string& fragment) {
  try {
    load();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos)
        << "message: " << e.message() << "\nexpected to contain: " << fragment;
    const std::string prefix = line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ParseError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a ParseError (" << fragment << ") but loading succeeded";
  return {};
}

/// Largest distance between same-named joints of two motions over all frames (`frameOffsetB`
/// shifts b's frames). Fails the test when a joint of `a` is missing in `b`.
inline double maxJointDistanceM(const Motion& a, const Motion& b, int frameOffsetB = 0) {
  const auto pa = computeAllPositions(a);
  const auto pb = computeAllPositions(b);
  double worst = 0.0;
  const int frames = std::min(a.frameCount(), b.frameCount() - frameOffsetB);
  EXPECT_GT(frames, 0);
  for (int j = 0; j < a.jointCount(); ++j) {
    const int k = b.skeleton().find(a.skeleton().joint(j).name);
    if (k < 0) {
      ADD_FAILURE() << "joint " << a.skeleton().joint(j).name << " missing";
      continue;
    }
    for (int f = 0; f < frames; ++f) {
      const auto& x = pa[static_cast<size_t>(f * a.jointCount() + j)];
      const auto& y = pb[static_cast<size_t>((f + frameOffsetB) * b.jointCount() + k)];
      worst = std::max(worst, (x - y).norm());
    }
  }
  return worst;
}

}  // namespace stepgraph::io::test
