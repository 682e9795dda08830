#include "stepgraph/analytics/Mirror.h"

#include <array>
#include <cctype>

namespace stepgraph {

namespace {

bool replaceFirst(std::string& s, std::string_view from, std::string_view to) {
  const size_t at = s.find(from);
  if (at == std::string::npos) return false;
  s.replace(at, from.size(), to);
  return true;
}

bool isSeparator(char c) {
  return c == '_' || c == '.' || c == '-' || c == ' ' || c == ':';
}

// Swaps a lone side letter (L/R/l/r) at the start or end when a separator sets it apart.
bool swapSideLetter(std::string& s) {
  auto flip = [](char c) -> char {
    switch (c) {
      case 'L':
        return 'R';
      case 'R':
        return 'L';
      case 'l':
        return 'r';
      case 'r':
        return 'l';
      default:
        return 0;
    }
  };
  const size_t n = s.size();
  if (n >= 2 && isSeparator(s[n - 2]) && flip(s[n - 1])) {
    s[n - 1] = flip(s[n - 1]);
    return true;
  }
  if (n >= 2 && isSeparator(s[1]) && flip(s[0])) {
    s[0] = flip(s[0]);
    return true;
  }
  return false;
}

}  // namespace

std::string mirrorName(std::string_view name, const Skeleton& skeleton) {
  std::string s(name);
  // Whole words first: Left/Right in the usual capitalisations.
  static constexpr std::array<std::array<std::string_view, 2>, 3> kWords = {
      {{"Left", "Right"}, {"left", "right"}, {"LEFT", "RIGHT"}}};
  for (const auto& pair : kWords) {
    std::string t = s;
    if (replaceFirst(t, pair[0], pair[1]) || replaceFirst(t, pair[1], pair[0])) return t;
  }
  if (swapSideLetter(s)) return s;
  // Bare prefix letters: "LHipJoint" (CMU BVH), "lfemur" (CMU ASF). Ambiguous on their own
  // ("root", "lowerback"), so only taken when the counterpart joint exists.
  if (s.size() >= 2) {
    std::string t = s;
    switch (t[0]) {
      case 'L':
        t[0] = 'R';
        break;
      case 'R':
        t[0] = 'L';
        break;
      case 'l':
        t[0] = 'r';
        break;
      case 'r':
        t[0] = 'l';
        break;
      default:
        return s;
    }
    if (skeleton.find(t) >= 0) return t;
  }
  return s;
}

std::vector<int> mirrorMap(const Skeleton& skeleton) {
  std::vector<int> map(static_cast<size_t>(skeleton.jointCount()));
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const Joint& joint = skeleton.joint(j);
    int twin = -1;
    if (joint.isEndSite) {
      // End sites are named after their joint; mirror through the parent.
      const int parentTwin = map[static_cast<size_t>(joint.parent)];
      for (int c : skeleton.children(parentTwin)) {
        if (skeleton.joint(c).isEndSite) twin = c;
      }
    } else {
      twin = skeleton.find(mirrorName(joint.name, skeleton));
    }
    map[static_cast<size_t>(j)] = twin >= 0 ? twin : j;
  }
  // Keep only symmetric pairs (a -> b implies b -> a).
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int twin = map[static_cast<size_t>(j)];
    if (map[static_cast<size_t>(twin)] != j) map[static_cast<size_t>(j)] = j;
  }
  return map;
}

Motion mirror(const Motion& motion, Axis lateralAxis) {
  const int axis = static_cast<int>(lateralAxis);
  const std::vector<int> twin = mirrorMap(motion.skeleton());
  // Reflection M = I with -1 on the lateral axis. For a rotation, M R M keeps the component of
  // the rotation axis along the lateral axis and flips the other two (and the angle sign), which
  // on a quaternion (w, v) is: w kept, v_lateral kept, the other two negated.
  auto reflectVector = [axis](Eigen::Vector3d v) {
    v[axis] = -v[axis];
    return v;
  };
  auto reflectRotation = [axis](const Eigen::Quaterniond& q) {
    Eigen::Quaterniond r = q;
    for (int a = 0; a < 3; ++a) {
      if (a != axis) r.coeffs()[a] = -r.coeffs()[a];
    }
    return r;
  };

  Skeleton skeleton = motion.skeleton();
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    skeleton.joint(j).restOffsetM =
        reflectVector(motion.skeleton().joint(twin[static_cast<size_t>(j)]).restOffsetM);
  }
  Motion out(skeleton, motion.frameTimeS(), motion.frameCount());
  for (int f = 0; f < motion.frameCount(); ++f) {
    for (int j = 0; j < motion.jointCount(); ++j) {
      const int t = twin[static_cast<size_t>(j)];
      out.setLocalTranslationM(f, j, reflectVector(motion.localTranslationM(f, t)));
      out.setLocalRotation(f, j, reflectRotation(motion.localRotation(f, t)));
    }
  }
  out.source() = motion.source();
  out.setUpAxis(motion.upAxis());
  return out;
}

}  // namespace stepgraph
