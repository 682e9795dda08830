// Up axes: names, the exact turn between file and model axes, and the detector (UpAxis.h).
#include "stepgraph/analytics/UpAxis.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

// The turn as a signed permutation: model[i] = sign[i] * file[from[i]]. One per file up axis,
// each a proper rotation taking that axis to +Y: +Z up (x, y, z) -> (x, z, -y), the usual Z-up
// to Y-up conversion; -Y up a half turn about Z.
struct Permutation {
  std::array<int, 3> from;
  std::array<double, 3> sign;
};

Permutation permutationFor(const UpDirection& up) {
  switch (up.axis) {
    case Axis::X:
      return up.negative ? Permutation{{1, 0, 2}, {1.0, -1.0, 1.0}}   // (y, -x, z)
                         : Permutation{{1, 0, 2}, {-1.0, 1.0, 1.0}};  // (-y, x, z)
    case Axis::Z:
      return up.negative ? Permutation{{0, 2, 1}, {1.0, -1.0, 1.0}}   // (x, -z, y)
                         : Permutation{{0, 2, 1}, {1.0, 1.0, -1.0}};  // (x, z, -y)
    case Axis::Y:
      break;
  }
  return up.negative ? Permutation{{0, 1, 2}, {-1.0, -1.0, 1.0}}  // (-x, -y, z)
                     : Permutation{{0, 1, 2}, {1.0, 1.0, 1.0}};
}

bool isIdentity(const UpDirection& up) {
  return up.axis == Axis::Y && !up.negative;
}

Eigen::Vector3d forward(const Permutation& p, const Eigen::Vector3d& v) {
  return {p.sign[0] * v[p.from[0]], p.sign[1] * v[p.from[1]], p.sign[2] * v[p.from[2]]};
}

Eigen::Vector3d backward(const Permutation& p, const Eigen::Vector3d& v) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i)
    out[p.from[static_cast<size_t>(i)]] = p.sign[static_cast<size_t>(i)] * v[i];
  return out;
}

// A rotation conjugated by a proper rotation P: the quaternion's vector part turns like a
// vector, w stays.
template <typename Turn>
void turnMotion(Motion& motion, Turn turn) {
  Skeleton& skeleton = motion.skeleton();
  for (int j = 0; j < skeleton.jointCount(); ++j)
    skeleton.joint(j).restOffsetM = turn(skeleton.joint(j).restOffsetM);
  for (int f = 0; f < motion.frameCount(); ++f) {
    for (int j = 0; j < motion.jointCount(); ++j) {
      motion.setLocalTranslationM(f, j, turn(motion.localTranslationM(f, j)));
      Eigen::Quaterniond q = motion.localRotation(f, j);
      q.vec() = turn(Eigen::Vector3d(q.vec()));
      motion.setLocalRotation(f, j, q);
    }
  }
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

double quantileOf(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

std::string normalizedName(std::string_view name) {
  const size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

// The head by name: "Head", "head", "mixamorig:Head", "Bip01 Head"; not "HeadTop_End" when a
// plain head exists.
int findHead(const Skeleton& skeleton) {
  int contains = -1;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (skeleton.joint(j).isEndSite) continue;
    const std::string name = normalizedName(skeleton.joint(j).name);
    if (name == "head") return j;
    if (contains < 0 && name.size() >= 4 && name.compare(name.size() - 4, 4, "head") == 0 &&
        name.find("fore") == std::string::npos)
      contains = j;
  }
  return contains;
}

constexpr std::array<UpDirection, 6> kDirections = {{{Axis::X, false},
                                                     {Axis::X, true},
                                                     {Axis::Y, false},
                                                     {Axis::Y, true},
                                                     {Axis::Z, false},
                                                     {Axis::Z, true}}};

double along(const Eigen::Vector3d& v, const UpDirection& up) {
  const double c = v[static_cast<int>(up.axis)];
  return up.negative ? -c : c;
}

}  // namespace

std::string upDirectionName(const UpDirection& up) {
  static constexpr const char* kNames[3] = {"X", "Y", "Z"};
  return std::string(up.negative ? "-" : "+") + kNames[static_cast<int>(up.axis)];
}

std::optional<UpDirection> parseUpDirection(std::string_view text) {
  UpDirection up;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    up.negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text.size() != 1) return std::nullopt;
  switch (std::tolower(static_cast<unsigned char>(text.front()))) {
    case 'x':
      up.axis = Axis::X;
      break;
    case 'y':
      up.axis = Axis::Y;
      break;
    case 'z':
      up.axis = Axis::Z;
      break;
    default:
      return std::nullopt;
  }
  return up;
}

Eigen::Vector3d toModelAxes(const Eigen::Vector3d& v, const UpDirection& fileUp) {
  return forward(permutationFor(fileUp), v);
}

Eigen::Vector3d toFileAxes(const Eigen::Vector3d& v, const UpDirection& fileUp) {
  return backward(permutationFor(fileUp), v);
}

void turnToModelAxes(Motion& motion, const UpDirection& fileUp) {
  if (!isIdentity(fileUp)) {
    const Permutation p = permutationFor(fileUp);
    turnMotion(motion, [&p](const Eigen::Vector3d& v) { return forward(p, v); });
  }
  motion.source().fileUp = fileUp;
  motion.setUpAxis(Axis::Y);
}

Motion inFileAxes(const Motion& motion) {
  Motion out = motion;
  const UpDirection fileUp = motion.source().fileUp;
  if (!isIdentity(fileUp)) {
    const Permutation p = permutationFor(fileUp);
    turnMotion(out, [&p](const Eigen::Vector3d& v) { return backward(p, v); });
  }
  out.source().fileUp = UpDirection{};
  return out;
}

UpAxisEstimate detectUpAxis(const UpAxisTracks& tracks) {
  UpAxisEstimate out;
  const size_t frames = tracks.root.size();
  const bool haveLeft = !tracks.leftFoot.empty(), haveRight = !tracks.rightFoot.empty();
  if (frames == 0 || (!haveLeft && !haveRight)) {
    out.reason = "no feet to stand on";
    return out;
  }
  auto sized = [frames](const std::vector<Eigen::Vector3d>& t) {
    return t.empty() || t.size() == frames;
  };
  if (!sized(tracks.leftFoot) || !sized(tracks.rightFoot) || !sized(tracks.top)) {
    out.reason = "tracks of different lengths";
    return out;
  }
  auto footMid = [&](size_t f) -> Eigen::Vector3d {
    if (haveLeft && haveRight) return 0.5 * (tracks.leftFoot[f] + tracks.rightFoot[f]);
    return haveLeft ? tracks.leftFoot[f] : tracks.rightFoot[f];
  };
  // The body's extension, frame by frame: feet to head (or to the pelvis without a head).
  const std::vector<Eigen::Vector3d>& high = tracks.top.empty() ? tracks.root : tracks.top;
  std::vector<Eigen::Vector3d> extension;
  std::vector<double> lengths;
  for (size_t f = 0; f < frames; ++f) {
    const Eigen::Vector3d e = high[f] - footMid(f);
    const double n = e.norm();
    if (!(n > 0.0) || !std::isfinite(n)) continue;
    extension.push_back(e / n);
    lengths.push_back(n);
  }
  if (extension.empty()) {
    out.reason = "the feet and the body coincide";
    return out;
  }
  std::array<double, 6> cosines{};
  for (size_t d = 0; d < kDirections.size(); ++d) {
    std::vector<double> c;
    c.reserve(extension.size());
    for (const Eigen::Vector3d& e : extension) c.push_back(along(e, kDirections[d]));
    cosines[d] = median(std::move(c));
  }
  size_t best = 0;
  for (size_t d = 1; d < cosines.size(); ++d) {
    if (cosines[d] > cosines[best]) best = d;
  }
  double runnerUp = -1.0;
  for (size_t d = 0; d < cosines.size(); ++d) {
    if (kDirections[d].axis != kDirections[best].axis) runnerUp = std::max(runnerUp, cosines[d]);
  }
  const UpDirection candidate = kDirections[best];
  // The floor: the lower foot's height along the candidate axis, frame by frame.
  std::vector<double> lowest;
  for (size_t f = 0; f < frames; ++f) {
    double h = std::numeric_limits<double>::max();
    if (haveLeft) h = std::min(h, along(tracks.leftFoot[f], candidate));
    if (haveRight) h = std::min(h, along(tracks.rightFoot[f], candidate));
    lowest.push_back(h);
  }
  const double bodyLength = median(lengths);
  out.extensionCos = cosines[best];
  out.runnerUpCos = runnerUp;
  out.floorSpread = (quantileOf(lowest, 0.9) - quantileOf(lowest, 0.1)) / bodyLength;
  out.up = candidate;
  // Upright: most of the extension lies along one axis (a standing or walking body has a
  // cosine near 1, a bent run above 0.8) and clearly more than along any other. A body lying
  // or crawling has no such axis, and the data cannot tell: +Y is assumed, as before.
  constexpr double kMinCos = 0.6, kMinMargin = 0.3;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers,
                "median cosine %.2f of the feet-to-%s line with %s, %.2f at most with another "
                "axis; floor spread %.2f body lengths",
                out.extensionCos, tracks.top.empty() ? "pelvis" : "head",
                upDirectionName(candidate).c_str(), std::max(0.0, runnerUp), out.floorSpread);
  // A body that travels along the axis it extends along crawls or lies on a sledge: the
  // extension then says nothing about up. Walking, running, even climbing stairs travel mostly
  // across it.
  std::array<double, 3> travel{};
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> c;
    for (const Eigen::Vector3d& p : tracks.root) c.push_back(p[axis]);
    travel[static_cast<size_t>(axis)] = quantileOf(c, 0.9) - quantileOf(std::move(c), 0.1);
  }
  const auto upIndex = static_cast<size_t>(candidate.axis);
  const double across = std::max(travel[(upIndex + 1) % 3], travel[(upIndex + 2) % 3]);
  if (travel[upIndex] > 0.5 * bodyLength && travel[upIndex] > across) {
    out.up = UpDirection{};
    out.reason = std::string("the body travels along the axis it extends along, ") +
                 upDirectionName(candidate) + " (crawling or lying?): " + numbers;
    return out;
  }
  if (out.extensionCos >= kMinCos && out.extensionCos - runnerUp >= kMinMargin) {
    out.sure = true;
    out.reason =
        std::string("the body extends along ") + upDirectionName(candidate) + " (" + numbers + ")";
    return out;
  }
  out.up = UpDirection{};
  out.reason = std::string("the body extends along no one axis (") + numbers + ")";
  return out;
}

UpAxisTracks upAxisTracks(const Motion& motion, int maxFrames) {
  UpAxisTracks tracks;
  const int frames = motion.frameCount();
  if (frames == 0 || motion.jointCount() == 0) return tracks;
  const int count = std::max(1, std::min(frames, maxFrames));
  std::vector<int> sampled;
  for (int i = 0; i < count; ++i) {
    sampled.push_back(count == 1 ? 0
                                 : static_cast<int>(std::lround(static_cast<double>(i) *
                                                                (frames - 1) / (count - 1))));
  }
  int leftAnkle = -1, rightAnkle = -1;
  try {
    const FootJoints feet = findFootJoints(motion.skeleton());
    leftAnkle = feet.leftAnkle;
    rightAnkle = feet.rightAnkle;
  } catch (const FootJointError&) {
    // No feet by name: the detector says it cannot tell.
  }
  const int head = findHead(motion.skeleton());
  const int joints = motion.jointCount();
  // The pelvis: joint 0, or below a root that never moves (Bandai's joint_Root at the origin):
  // the child that moves most, as locomotionRootJoint follows it. Joint 0's world position is
  // its local translation, so whether it moves is known without any kinematics; only a root
  // that stays put needs the ranges of the joints below it (two passes over the sampled frames
  // then, keeping O(joints) memory for a 10,000-joint skeleton).
  Pose pose;
  std::vector<Eigen::Vector3d> lo(static_cast<size_t>(joints)), hi(static_cast<size_t>(joints));
  for (size_t k = 0; k < sampled.size(); ++k) {
    const Eigen::Vector3d& p = motion.rootTranslationM(sampled[k]);
    lo[0] = k == 0 ? p : lo[0].cwiseMin(p);
    hi[0] = k == 0 ? p : hi[0].cwiseMax(p);
  }
  auto range = [&](int joint) {
    return (hi[static_cast<size_t>(joint)] - lo[static_cast<size_t>(joint)]).maxCoeff();
  };
  if (sampled.size() > 1 && range(0) == 0.0) {
    for (size_t k = 0; k < sampled.size(); ++k) {
      computePose(motion, sampled[k], pose);
      for (int j = 0; j < joints; ++j) {
        const auto u = static_cast<size_t>(j);
        lo[u] = k == 0 ? pose.positionsM[u] : lo[u].cwiseMin(pose.positionsM[u]);
        hi[u] = k == 0 ? pose.positionsM[u] : hi[u].cwiseMax(pose.positionsM[u]);
      }
    }
  }
  int root = 0;
  while (sampled.size() > 1 && range(root) == 0.0) {
    const std::vector<int> children = motion.skeleton().children(root);
    if (children.empty()) break;
    int next = children.front();
    for (const int c : children) {
      if (range(c) > range(next)) next = c;
    }
    root = next;
  }
  // The tracks: only the chains from the root to the pelvis, the feet and the head.
  const std::vector<int> chains =
      jointChains(motion.skeleton(), {root, leftAnkle, rightAnkle, head});
  for (const int f : sampled) {
    computePoseOf(motion, f, chains, pose);
    tracks.root.push_back(pose.positionsM[static_cast<size_t>(root)]);
    if (leftAnkle >= 0) tracks.leftFoot.push_back(pose.positionsM[static_cast<size_t>(leftAnkle)]);
    if (rightAnkle >= 0)
      tracks.rightFoot.push_back(pose.positionsM[static_cast<size_t>(rightAnkle)]);
    if (head >= 0) tracks.top.push_back(pose.positionsM[static_cast<size_t>(head)]);
  }
  return tracks;
}

}  // namespace stepgraph
