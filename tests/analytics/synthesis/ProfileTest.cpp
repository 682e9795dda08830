// Velocity profiles: endpoint and linear meet both requested endpoints exactly; literal is the
// paper's equation (1) term by term; the endpoint form falls back to the offset form when the
// graph's endpoints are (nearly) equal.
#include <gtest/gtest.h>

#include <cmath>

#include "stepgraph/analytics/SynthesisProfile.h"

namespace stepgraph {
namespace {

const std::vector<double> kMeans = {1.3, 1.5, 2.6, 3.3, 3.5};

TEST(SynthesisProfile, EndpointMeetsBothEndpointsAndKeepsTheShape) {
  const VelocityProfile p = computeVelocityProfile(kMeans, 1.1, 4.0, ProfileKind::Endpoint);
  ASSERT_EQ(p.speedsMps.size(), kMeans.size());
  EXPECT_DOUBLE_EQ(p.speedsMps.front(), 1.1);
  EXPECT_DOUBLE_EQ(p.speedsMps.back(), 4.0);
  const double lambda = (4.0 - 1.1) / (3.5 - 1.3);
  EXPECT_NEAR(p.lambda, lambda, 1e-12);
  for (size_t s = 0; s < kMeans.size(); ++s) {
    EXPECT_NEAR(p.speedsMps[s], 1.1 + lambda * (kMeans[s] - 1.3), 1e-12) << "step " << s;
  }
  EXPECT_FALSE(p.offsetFallback);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(SynthesisProfile, LinearIsTheRampBetweenTheEndpoints) {
  const VelocityProfile p = computeVelocityProfile(kMeans, 1.1, 4.0, ProfileKind::Linear);
  EXPECT_DOUBLE_EQ(p.speedsMps.front(), 1.1);
  EXPECT_DOUBLE_EQ(p.speedsMps.back(), 4.0);
  for (size_t s = 0; s < kMeans.size(); ++s) {
    EXPECT_NEAR(p.speedsMps[s], 1.1 + (4.0 - 1.1) * s / 4.0, 1e-12);
  }
}

TEST(SynthesisProfile, LiteralIsEquationOne) {
  const double v1 = 1.1, vn = 4.0;
  const VelocityProfile p = computeVelocityProfile(kMeans, v1, vn, ProfileKind::Literal);
  const double lambda = std::abs(v1 - vn) / std::abs(1.3 - 3.5);
  EXPECT_NEAR(p.lambda, lambda, 1e-12);
  for (size_t s = 0; s < kMeans.size(); ++s) EXPECT_NEAR(p.speedsMps[s], lambda * kMeans[s], 1e-12);
  // A pure scale cannot meet both endpoints here: v1 / m1 != vn / mn.
  EXPECT_GT(std::abs(p.speedsMps.front() - v1), 0.1);
  EXPECT_GT(std::abs(p.speedsMps.back() - vn), 0.1);
  // It does when the offset is zero: the request is itself a scaled graph.
  const VelocityProfile scaled =
      computeVelocityProfile(kMeans, 1.3 * 1.2, 3.5 * 1.2, ProfileKind::Literal);
  EXPECT_NEAR(scaled.speedsMps.front(), 1.3 * 1.2, 1e-12);
  EXPECT_NEAR(scaled.speedsMps.back(), 3.5 * 1.2, 1e-12);
}

TEST(SynthesisProfile, LiteralIgnoresTheDirectionOfTheRequest) {
  // |v1 - vn| loses the sign: asking a rising graph to fall still scales it up.
  const VelocityProfile p = computeVelocityProfile(kMeans, 4.0, 1.1, ProfileKind::Literal);
  EXPECT_LT(p.speedsMps.front(), p.speedsMps.back());
}

TEST(SynthesisProfile, EndpointFallsBackToTheOffsetFormOnAFlatGraph) {
  const std::vector<double> flat = {3.0, 2.0, 1.0, 2.0, 3.02};  // run>stop>run-like
  const VelocityProfile p = computeVelocityProfile(flat, 2.5, 3.5, ProfileKind::Endpoint);
  EXPECT_TRUE(p.offsetFallback);
  ASSERT_FALSE(p.warnings.empty());
  EXPECT_NE(p.warnings.front().find("offset form"), std::string::npos) << p.warnings.front();
  EXPECT_DOUBLE_EQ(p.speedsMps.front(), 2.5);
  EXPECT_DOUBLE_EQ(p.speedsMps.back(), 3.5);
  // Offset ramps from -0.5 to +0.48: the middle step keeps the graph's dip.
  EXPECT_NEAR(p.speedsMps[2], 1.0 + 0.5 * (-0.5) + 0.5 * (3.5 - 3.02), 1e-12);
}

TEST(SynthesisProfile, EndpointWarnsWhenTheRequestOpposesTheGraph) {
  const VelocityProfile p = computeVelocityProfile(kMeans, 3.0, 1.5, ProfileKind::Endpoint);
  EXPECT_LT(p.lambda, 0.0);
  EXPECT_FALSE(p.warnings.empty());
  EXPECT_DOUBLE_EQ(p.speedsMps.front(), 3.0);
  EXPECT_DOUBLE_EQ(p.speedsMps.back(), 1.5);
}

TEST(SynthesisProfile, NegativeSpeedsAreClampedWithAWarning) {
  const std::vector<double> dip = {2.0, 0.2, 2.0, 2.5};
  const VelocityProfile p = computeVelocityProfile(dip, 0.1, 1.0, ProfileKind::Endpoint);
  for (double v : p.speedsMps) EXPECT_GE(v, 0.0);
  EXPECT_FALSE(p.warnings.empty());
}

TEST(SynthesisProfile, RejectsBadInput) {
  EXPECT_THROW(computeVelocityProfile({}, 1.0, 2.0, ProfileKind::Endpoint), std::invalid_argument);
  EXPECT_THROW(computeVelocityProfile(kMeans, NAN, 2.0, ProfileKind::Linear),
               std::invalid_argument);
}

TEST(SynthesisProfile, NamesRoundTrip) {
  for (ProfileKind k : {ProfileKind::Endpoint, ProfileKind::Literal, ProfileKind::Linear}) {
    EXPECT_EQ(profileKindFromName(profileKindName(k)), k);
  }
  EXPECT_FALSE(profileKindFromName("ramp").has_value());
}

}  // namespace
}  // namespace stepgraph
