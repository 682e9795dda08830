// parallelFor: every index once, whatever the thread count, and a worker's exception reaches
// the caller instead of terminating the process.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "stepgraph/analytics/ParallelFor.h"

namespace stepgraph {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (int threads : {0, 1, 2, 5}) {
    std::vector<std::atomic<int>> hits(1000);
    parallelFor(1000, threads, [&](int i) { ++hits[static_cast<size_t>(i)]; });
    for (size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i].load(), 1) << "index " << i;
  }
  int calls = 0;
  parallelFor(0, 4, [&](int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheFirstErrorAfterJoining) {
  for (int threads : {1, 3}) {
    std::atomic<int> started{0};
    EXPECT_THROW(parallelFor(10000, threads,
                             [&](int i) {
                               ++started;
                               if (i == 17) throw std::runtime_error("take 17 is bad");
                             }),
                 std::runtime_error)
        << threads << " threads";
    // One thread hands out indices in order, so it stops right after the failure. (With more,
    // the others may finish every index before the failing one is noticed: only the rethrow
    // is certain.)
    if (threads == 1) {
      EXPECT_EQ(started.load(), 18);
    }
  }
}

}  // namespace
}  // namespace stepgraph
