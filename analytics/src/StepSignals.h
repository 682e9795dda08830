#pragma once
// Small signal utilities shared by the contact and step detectors (private to analytics/src).
// Everything works on per-frame series; windows are given in frames, converted from seconds by
// the callers so that thresholds stay frame-rate independent.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace stepgraph::detail {

/// Frames covering `seconds` at `frameTimeS`, at least `minimum`.
inline int framesFor(double seconds, double frameTimeS, int minimum = 1) {
  return std::max(minimum, static_cast<int>(std::lround(seconds / frameTimeS)));
}

/// The q-quantile (0..1) of `values` (nearest rank); 0 for an empty series.
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  const auto rank = static_cast<size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

/// Speed (norm of the central difference over +-halfSpan frames, one-sided at the ends).
/// `take` extracts the components that count (all three, or the horizontal two).
template <typename Take>
std::vector<double> speedSeries(const std::vector<Eigen::Vector3d>& points, double frameTimeS,
                                int halfSpan, Take take) {
  const int n = static_cast<int>(points.size());
  std::vector<double> speed(points.size(), 0.0);
  if (n < 2) return speed;
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - halfSpan);
    const int b = std::min(n - 1, f + halfSpan);
    if (b == a) continue;
    const Eigen::Vector3d d = points[static_cast<size_t>(b)] - points[static_cast<size_t>(a)];
    speed[static_cast<size_t>(f)] = take(d).norm() / ((b - a) * frameTimeS);
  }
  return speed;
}

// Central-difference velocity of a joint track at every frame (one-sided at the ends).
inline std::vector<Eigen::Vector3d> velocitySeries(const std::vector<Eigen::Vector3d>& points,
                                                   double frameTimeS, int halfSpan) {
  const int n = static_cast<int>(points.size());
  std::vector<Eigen::Vector3d> v(points.size(), Eigen::Vector3d::Zero());
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - halfSpan);
    const int b = std::min(n - 1, f + halfSpan);
    if (b > a) {
      v[static_cast<size_t>(f)] =
          (points[static_cast<size_t>(b)] - points[static_cast<size_t>(a)]) /
          ((b - a) * frameTimeS);
    }
  }
  return v;
}

// Speed of the stillest point of the foot: the foot is rigid, so the velocity of a point a
// fraction s along the ankle -> toe line is (1 - s) v_ankle + s v_toe. A planted foot always has
// such a point nearly at rest (the heel, the ball or the toes, as it rolls), a sliding foot has
// none. s runs a quarter beyond the toe joint, which sits at the ball of the foot in most rigs.
inline double stillestPointSpeedMps(const Eigen::Vector3d& ankleMps,
                                    const Eigen::Vector3d& toeMps) {
  constexpr double kMaxFraction = 1.25;
  const Eigen::Vector3d b = toeMps - ankleMps;
  const double bb = b.squaredNorm();
  const double s = bb > 1e-18 ? std::clamp(-ankleMps.dot(b) / bb, 0.0, kMaxFraction) : 0.0;
  return (ankleMps + s * b).norm();
}

/// Two-threshold state machine: enters when `enter(f)` holds, stays while `stay(f)` holds.
/// Hysteresis keeps a noisy signal hovering at one threshold from toggling every frame.
template <typename Enter, typename Stay>
std::vector<unsigned char> hysteresis(int frames, Enter enter, Stay stay) {
  std::vector<unsigned char> state(static_cast<size_t>(std::max(frames, 0)), 0);
  bool on = false;
  for (int f = 0; f < frames; ++f) {
    on = on ? stay(f) : enter(f);
    state[static_cast<size_t>(f)] = on ? 1 : 0;
  }
  return state;
}

/// Majority vote over a centred window of `window` frames (odd; 1 = no filtering). Near the
/// ends the window shrinks symmetrically so the first and last frames keep their own value.
inline std::vector<unsigned char> medianFilter(const std::vector<unsigned char>& flags,
                                               int window) {
  const int n = static_cast<int>(flags.size());
  const int half = std::max(0, window / 2);
  if (half == 0) return flags;
  std::vector<unsigned char> out(flags.size(), 0);
  for (int f = 0; f < n; ++f) {
    const int h = std::min({half, f, n - 1 - f});
    int ones = 0;
    for (int g = f - h; g <= f + h; ++g) ones += flags[static_cast<size_t>(g)];
    out[static_cast<size_t>(f)] = (2 * ones > 2 * h + 1) ? 1 : 0;
  }
  return out;
}

struct Run {
  int first = 0;  ///< inclusive
  int last = 0;   ///< inclusive
  int length() const { return last - first + 1; }
};

/// Maximal runs of set flags.
inline std::vector<Run> runsOf(const std::vector<unsigned char>& flags) {
  std::vector<Run> runs;
  const int n = static_cast<int>(flags.size());
  for (int f = 0; f < n;) {
    if (!flags[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < n && flags[static_cast<size_t>(g + 1)]) ++g;
    runs.push_back({f, g});
    f = g + 1;
  }
  return runs;
}

/// Fills gaps shorter than `minGap` frames between two runs, then clears runs shorter than
/// `minRun` frames. Runs touching the first or last frame are kept whatever their length: the
/// take may have cut them.
inline void cleanRuns(std::vector<unsigned char>& flags, int minGap, int minRun) {
  const int n = static_cast<int>(flags.size());
  auto runs = runsOf(flags);
  for (size_t i = 0; i + 1 < runs.size(); ++i) {
    const int gap = runs[i + 1].first - runs[i].last - 1;
    if (gap < minGap) {
      for (int f = runs[i].last + 1; f < runs[i + 1].first; ++f) flags[static_cast<size_t>(f)] = 1;
    }
  }
  for (const Run& r : runsOf(flags)) {
    if (r.length() >= minRun || r.first == 0 || r.last == n - 1) continue;
    for (int f = r.first; f <= r.last; ++f) flags[static_cast<size_t>(f)] = 0;
  }
}

inline double median(std::vector<double> values) {
  return quantile(std::move(values), 0.5);
}

}  // namespace stepgraph::detail
