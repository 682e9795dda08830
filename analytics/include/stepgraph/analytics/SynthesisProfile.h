#pragma once
// Per-step velocity profiles for synthesis: how the mean transition graph is turned into the
// velocity of every synthesised step, given the requested origin and target velocities.
//
//   literal   the paper's equation (1): lambda = |v1 - vn| / |m1 - mn|, v(s) = lambda * m(s).
//             A pure scale: it meets both endpoints only when v1 / m1 == vn / mn, i.e. when
//             the affine offset between request and graph happens to be zero (docs/method.md).
//   endpoint  the default: v(s) = v1 + lambda' * (m(s) - m1), lambda' = (vn - v1) / (mn - m1).
//             Affine, so both endpoints are met exactly and the graph's shape is kept. When
//             |mn - m1| is near zero lambda' explodes; then an offset form is used instead,
//             v(s) = m(s) + (1 - t)(v1 - m1) + t (vn - mn), t = (s - 1) / (n - 1), with a warning.
//   linear    the straight ramp from v1 to vn the paper rejects; kept as the baseline.

#include <optional>
#include <string>
#include <vector>

namespace stepgraph {

enum class ProfileKind : unsigned char { Endpoint, Literal, Linear };

const char* profileKindName(ProfileKind kind);
/// "endpoint", "literal", "linear" (exact, lower case); nullopt otherwise.
std::optional<ProfileKind> profileKindFromName(const std::string& name);

struct VelocityProfile {
  ProfileKind kind = ProfileKind::Endpoint;
  std::vector<double> speedsMps;  ///< one per synthesised step
  /// literal: eq. (1)'s lambda; endpoint: lambda' (1 in the offset fallback); linear: 0.
  double lambda = 0.0;
  bool offsetFallback = false;  ///< endpoint only: the near-zero-denominator offset form was used
  std::vector<std::string> warnings;
};

/// Below this |mn - m1| (m/s) the endpoint form falls back to the offset form: lambda' would
/// otherwise amplify measurement noise in the graph by more than 1 / 0.05 = 20.
constexpr double kProfileDenominatorEpsMps = 0.05;

/// meanMps: the graph's mean velocity of each synthesised step, in order (n >= 1).
/// Negative results are clamped to 0 m/s with a warning. Throws std::invalid_argument on an
/// empty graph or non-finite input.
VelocityProfile computeVelocityProfile(const std::vector<double>& meanMps, double v1Mps,
                                       double vnMps, ProfileKind kind);

/// Where the requested velocities apply. Ordinarily at the first and last step (the paper:
/// "the velocity of the character at step s1 ... when it reaches step sn"). From rest (a
/// transition out of stand whose first step leaves rest) the origin velocity is the speed of
/// the rest itself, before the first step: the profile runs from a point of 0 m/s mean placed
/// before the step out of rest, so that step keeps its measured share of the acceleration
/// instead of being pinned to the rest's speed (0 m/s would be a step that goes nowhere).
/// Likewise into rest, after the last step.
struct ProfileAnchors {
  bool restBefore = false;
  bool restAfter = false;
};
/// The profile with rest anchors: computed on the means with a 0 m/s point prepended
/// (appended) for each rest anchor, which is then dropped from the result.
VelocityProfile computeVelocityProfile(const std::vector<double>& meanMps, double v1Mps,
                                       double vnMps, ProfileKind kind, ProfileAnchors anchors);

}  // namespace stepgraph
