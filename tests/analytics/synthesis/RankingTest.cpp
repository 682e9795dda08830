// Clip ranking: a straight request never takes a backward, sideways or turning clip while a
// straight one exists; it says when no clip reaches the wanted speed; it prefers the clip that
// follows the previous one in its take, and clips whose contacts agree at the seam.
#include <gtest/gtest.h>

#include "stepgraph/analytics/SynthesisClipRanking.h"

namespace stepgraph {
namespace {

StepClip walk(const std::string& take, double v, int start = 10, int end = 40) {
  StepClip c;
  c.take = {take};
  c.action = "walk";
  c.foot = Foot::Left;
  c.startFrame = start;
  c.endFrame = end;
  c.speedMps = v;
  return c;
}

struct Pool {
  std::vector<StepClip> clips;
  std::vector<ClipTraits> traits;
  std::vector<int> all() const {
    std::vector<int> out;
    for (size_t i = 0; i < clips.size(); ++i) out.push_back(static_cast<int>(i));
    return out;
  }
  void add(StepClip c, ClipTraits t = {}) {
    clips.push_back(std::move(c));
    traits.push_back(t);
  }
  std::optional<RankedChoice> rank(const RankingStep& step) const {
    return rankClips(clips, clipNeighbours(clips), all(), step,
                     [this](int c) -> const ClipTraits& { return traits[static_cast<size_t>(c)]; },
                     {});
  }
};

RankingStep wanting(double v) {
  RankingStep s;
  s.action = "walk";
  s.wantedMps = v;
  return s;
}

TEST(SynthesisRanking, AStraightRequestNeverTakesABackwardSidewaysOrTurningClip) {
  Pool pool;
  ClipTraits backward, sideways, turning;
  backward.travelVsFacingDeg = 175.0;
  sideways.travelVsFacingDeg = -80.0;
  turning.turnDeg = 24.0;
  pool.add(walk("back", 1.3), backward);  // exactly the wanted speed, but backwards
  pool.add(walk("side", 1.3), sideways);
  pool.add(walk("turn", 1.3), turning);
  pool.add(walk("a", 1.1));
  pool.add(walk("b", 1.6));
  const auto r = pool.rank(wanting(1.3));
  ASSERT_TRUE(r);
  for (int c : {r->choice.primary, r->choice.secondary}) {
    if (c < 0) continue;
    EXPECT_GE(c, 3) << "chose " << pool.clips[static_cast<size_t>(c)].take.id;
  }
  EXPECT_EQ(r->ranking.brokeRules, 3);
  EXPECT_FALSE(r->ranking.rulesRelaxed);
  EXPECT_TRUE(r->ranking.reaches);
  // The ranking lists why the rule breakers were not taken.
  int listed = 0;
  for (const RankedClip& k : r->ranking.best) listed += k.rule.empty() ? 0 : 1;
  EXPECT_GT(listed, 0);
  // Only rule breakers: the least bad is used, and the ranking says the rules were relaxed.
  Pool bad;
  bad.add(walk("back", 1.3), backward);
  bad.add(walk("turn", 1.2), turning);
  const auto relaxed = bad.rank(wanting(1.3));
  ASSERT_TRUE(relaxed);
  EXPECT_TRUE(relaxed->ranking.rulesRelaxed);
}

TEST(SynthesisRanking, SaysWhenNoClipReachesTheWantedSpeed) {
  Pool pool;
  pool.add(walk("slow", 1.0));
  const auto r = pool.rank(wanting(2.0));
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->choice.single());
  EXPECT_FALSE(r->ranking.reaches);
  EXPECT_NEAR(r->ranking.reachMps, 1.0 * 1.15 * 1.1, 1e-9);  // stride and cadence at their bounds
  // A flight takes no cadence: a clip flying for half its step reaches less.
  Pool flying;
  ClipTraits flies;
  flies.flightFrames = 15;
  flying.add(walk("run", 1.0), flies);
  const auto f = flying.rank(wanting(2.0));
  EXPECT_NEAR(f->ranking.reachMps, 1.0 * 1.15 / (0.5 / 1.1 + 0.5), 1e-9);
  // An enclosing pair meets any speed between its clips.
  pool.add(walk("fast", 2.4));
  EXPECT_TRUE(pool.rank(wanting(2.0))->ranking.reaches);
}

TEST(SynthesisRanking, PrefersTheTakesOwnNextStepAndSeamsWhoseContactsAgree) {
  Pool pool;
  pool.add(walk("take", 1.3, 10, 40));   // 0: the previous step's clip
  pool.add(walk("take", 1.25, 40, 70));  // 1: what follows it in its take
  pool.add(walk("other", 1.3, 10, 40));  // 2: as fast as wanted, from another take
  RankingStep step = wanting(1.3);
  step.previousClips = {0};
  std::vector<int> candidates = {1, 2};
  auto rank = [&](const std::vector<ClipTraits>& traits) {
    return rankClips(pool.clips, clipNeighbours(pool.clips), candidates, step,
                     [&](int c) -> const ClipTraits& { return traits[static_cast<size_t>(c)]; },
                     {});
  };
  std::vector<ClipTraits> traits(3);
  EXPECT_EQ(rank(traits)->choice.primary, 1);
  // The previous step ended in flight (its stance foot up); a clip starting in double support
  // would ask a swinging foot to be planted at the seam.
  step.previousStanceDownAtEnd = false;
  traits[1].trailingDownAtStart = true;
  EXPECT_EQ(rank(traits)->choice.primary, 2);
  EXPECT_GT(rank(traits)->ranking.best.back().seamCost, 0.0);
}

}  // namespace
}  // namespace stepgraph
