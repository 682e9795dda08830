#include "stepgraph/analytics/SynthesisProfile.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {

const char* profileKindName(ProfileKind kind) {
  switch (kind) {
    case ProfileKind::Endpoint:
      return "endpoint";
    case ProfileKind::Literal:
      return "literal";
    case ProfileKind::Linear:
      return "linear";
  }
  return "endpoint";
}

std::optional<ProfileKind> profileKindFromName(const std::string& name) {
  if (name == "endpoint") return ProfileKind::Endpoint;
  if (name == "literal") return ProfileKind::Literal;
  if (name == "linear") return ProfileKind::Linear;
  return std::nullopt;
}

VelocityProfile computeVelocityProfile(const std::vector<double>& meanMps, double v1Mps,
                                       double vnMps, ProfileKind kind) {
  if (meanMps.empty()) throw std::invalid_argument("velocity profile: the graph has no steps");
  if (!std::isfinite(v1Mps) || !std::isfinite(vnMps)) {
    throw std::invalid_argument("velocity profile: requested velocities must be finite");
  }
  for (double m : meanMps) {
    if (!std::isfinite(m)) throw std::invalid_argument("velocity profile: non-finite graph mean");
  }
  VelocityProfile profile;
  profile.kind = kind;
  const size_t n = meanMps.size();
  const double m1 = meanMps.front();
  const double mn = meanMps.back();
  profile.speedsMps.resize(n);
  // Position of step s along the transition, 0 at the first step and 1 at the last.
  auto t = [n](size_t s) {
    return n > 1 ? static_cast<double>(s) / static_cast<double>(n - 1) : 0.0;
  };

  if (n == 1 && vnMps != v1Mps) {
    profile.warnings.push_back("the transition has a single step: only the origin velocity " +
                               fixedText(v1Mps, 3) + " m/s can be met (target " +
                               fixedText(vnMps, 3) + " m/s ignored)");
  }

  switch (kind) {
    case ProfileKind::Literal: {
      const double denominator = std::abs(m1 - mn);
      if (denominator < 1e-9) {
        // Eq. (1) is undefined; the closest pure scale matches the mean of the endpoints.
        profile.lambda = (m1 + mn) > 1e-9 ? (v1Mps + vnMps) / (m1 + mn) : 1.0;
        profile.warnings.push_back(
            "literal profile: |v1_mean - vn_mean| = 0, equation (1) is undefined; using "
            "lambda = (v1 + vn) / (v1_mean + vn_mean) = " +
            fixedText(profile.lambda, 4));
      } else {
        profile.lambda = std::abs(v1Mps - vnMps) / denominator;
      }
      for (size_t s = 0; s < n; ++s) profile.speedsMps[s] = profile.lambda * meanMps[s];
      if (profile.lambda > 2.0 || profile.lambda < 0.5) {
        profile.warnings.push_back(
            "literal profile: lambda = " + fixedText(profile.lambda, 3) +
            " scales every step of the graph (|v1 - vn| = " +
            fixedText(std::abs(v1Mps - vnMps), 3) +
            " m/s against |v1_mean - vn_mean| = " + fixedText(denominator, 3) + " m/s)");
      }
      break;
    }
    case ProfileKind::Endpoint: {
      const double denominator = mn - m1;
      if (n > 1 && std::abs(denominator) >= kProfileDenominatorEpsMps) {
        profile.lambda = (vnMps - v1Mps) / denominator;
        if (profile.lambda < 0.0) {
          profile.warnings.push_back(
              "endpoint profile: the requested change (" + fixedText(vnMps - v1Mps, 3) +
              " m/s) opposes the graph's (" + fixedText(denominator, 3) +
              " m/s): lambda' = " + fixedText(profile.lambda, 4) + " mirrors the graph's shape");
        }
        for (size_t s = 0; s < n; ++s) {
          profile.speedsMps[s] = v1Mps + profile.lambda * (meanMps[s] - m1);
        }
        // Guard the last step against rounding: the endpoints are exact by contract.
        profile.speedsMps[n - 1] = vnMps;
      } else {
        profile.offsetFallback = true;
        profile.lambda = 1.0;
        if (n > 1) {
          profile.warnings.push_back(
              "endpoint profile: |vn_mean - v1_mean| = " + fixedText(std::abs(denominator), 4) +
              " m/s is below " + fixedText(kProfileDenominatorEpsMps, 2) +
              " m/s, so lambda' is unstable; using the offset form v(s) = v_mean(s) + a ramp of "
              "offsets");
        }
        for (size_t s = 0; s < n; ++s) {
          profile.speedsMps[s] = meanMps[s] + (1.0 - t(s)) * (v1Mps - m1) + t(s) * (vnMps - mn);
        }
        if (n > 1) profile.speedsMps[n - 1] = vnMps;
      }
      profile.speedsMps[0] = v1Mps;
      break;
    }
    case ProfileKind::Linear: {
      profile.lambda = 0.0;
      for (size_t s = 0; s < n; ++s) profile.speedsMps[s] = v1Mps + t(s) * (vnMps - v1Mps);
      break;
    }
  }

  for (size_t s = 0; s < n; ++s) {
    if (profile.speedsMps[s] < 0.0) {
      profile.warnings.push_back("step " + std::to_string(s) + ": the profile gives " +
                                 fixedText(profile.speedsMps[s], 3) + " m/s; clamped to 0");
      profile.speedsMps[s] = 0.0;
    }
  }
  return profile;
}

VelocityProfile computeVelocityProfile(const std::vector<double>& meanMps, double v1Mps,
                                       double vnMps, ProfileKind kind, ProfileAnchors anchors) {
  if (!anchors.restBefore && !anchors.restAfter)
    return computeVelocityProfile(meanMps, v1Mps, vnMps, kind);
  if (meanMps.empty()) throw std::invalid_argument("velocity profile: the graph has no steps");
  std::vector<double> extended;
  if (anchors.restBefore) extended.push_back(0.0);
  extended.insert(extended.end(), meanMps.begin(), meanMps.end());
  if (anchors.restAfter) extended.push_back(0.0);
  VelocityProfile profile = computeVelocityProfile(extended, v1Mps, vnMps, kind);
  if (anchors.restBefore) profile.speedsMps.erase(profile.speedsMps.begin());
  if (anchors.restAfter) profile.speedsMps.pop_back();
  return profile;
}

}  // namespace stepgraph
