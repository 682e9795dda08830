// Finding the ankle and toe joints of both feet by name.

#include <array>
#include <cctype>
#include <sstream>
#include <string_view>

#include "stepgraph/analytics/Contacts.h"

namespace stepgraph {

namespace {

// Lowercase, without a namespace prefix ("mixamorig:LeftFoot") and without separators, so
// that "Foot_L", "foot.l" and "FootL" compare equal.
std::string normalize(std::string_view name) {
  const size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  out.reserve(name.size());
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
  }
  return out;
}

// Patterns with the side spelled as a word ({W}: left/right) or a letter ({S}: l/r). Ankle
// names come before foot names: in skeletons that have both (Kinect's AnkleLeft/FootLeft), the
// "foot" is the point below and ahead of the ankle, found then as the ankle's child.
constexpr std::array<std::string_view, 14> kAnklePatterns = {
    "{W}ankle", "{S}ankle",     "ankle{S}",      "ankle{W}", "{W}foot",  "{S}foot", "foot{S}",
    "foot{W}",  "bip01{S}foot", "bip001{S}foot", "{W}talus", "{S}talus", "{W}heel", "{S}heel"};
constexpr std::array<std::string_view, 20> kToePatterns = {
    "{W}toebase",   "{S}toebase",    "toebase{S}", "toebase{W}", "{W}toe",  "{S}toe",    "toe{S}",
    "toe{W}",       "{W}toes",       "{S}toes",    "toes{S}",    "toes{W}", "{W}toe0",   "{S}toe0",
    "bip01{S}toe0", "bip001{S}toe0", "{W}ball",    "{S}ball",    "ball{S}", "{W}footend"};

std::string expand(std::string_view pattern, bool left) {
  std::string out(pattern);
  auto replaceAll = [&out](std::string_view key, std::string_view value) {
    for (size_t at = out.find(key); at != std::string::npos; at = out.find(key)) {
      out.replace(at, key.size(), value);
    }
  };
  replaceAll("{W}", left ? "left" : "right");
  replaceAll("{S}", left ? "l" : "r");
  return out;
}

// The name without a character prefix: what follows the last '_' or blank ("Character1_LeftFoot",
// MotionBuilder's HumanIK naming, "Bip01 LeftFoot"), normalized; empty when there is none.
std::string withoutPrefix(std::string_view name) {
  const size_t cut = name.find_last_of("_ ");
  if (cut == std::string_view::npos || cut + 1 >= name.size()) return {};
  return normalize(name.substr(cut + 1));
}

template <size_t N>
int findByPatterns(const Skeleton& skeleton, const std::array<std::string_view, N>& patterns,
                   bool left, std::string* tried) {
  std::vector<std::string> normalized, unprefixed;
  normalized.reserve(static_cast<size_t>(skeleton.jointCount()));
  for (const Joint& j : skeleton.joints()) {
    normalized.push_back(normalize(j.name));
    unprefixed.push_back(withoutPrefix(j.name));
  }
  // Whole names first; only when none matches, names behind a prefix.
  for (const auto* names : {&normalized, &unprefixed}) {
    for (const std::string_view pattern : patterns) {
      const std::string want = expand(pattern, left);
      if (tried && names == &normalized) *tried += (tried->empty() ? "" : ", ") + want;
      for (int i = 0; i < skeleton.jointCount(); ++i) {
        if ((*names)[static_cast<size_t>(i)] == want) return i;
      }
    }
  }
  return -1;
}

// The first kMaxListed joint names (a message must stay readable for a 10,000-joint skeleton;
// real ones have about 30).
std::string jointList(const Skeleton& skeleton) {
  constexpr int kMaxListed = 60;
  std::string out;
  int listed = 0, more = 0;
  for (const Joint& j : skeleton.joints()) {
    if (j.isEndSite) continue;
    if (listed++ < kMaxListed) {
      out += (out.empty() ? "" : ", ") + j.name;
    } else {
      ++more;
    }
  }
  if (more > 0) out += ", ... (" + std::to_string(more) + " more)";
  return out;
}

int findNamed(const Skeleton& skeleton, const std::string& name, const char* role) {
  const int index = skeleton.find(name);
  if (index < 0) {
    throw FootJointError(
        "the foot mapping names '" + name + "' as the " + role +
        " joint, but the skeleton has no such joint (joints: " + jointList(skeleton) + ")");
  }
  return index;
}

void resolveSide(const Skeleton& skeleton, bool left, const std::string& ankleName,
                 const std::string& toeName, int& ankle, int& toe,
                 std::vector<std::string>& warnings) {
  const char* side = left ? "left" : "right";
  const std::string ankleRole = std::string(side) + " ankle";
  const std::string toeRole = std::string(side) + " toe";
  if (!ankleName.empty()) {
    ankle = findNamed(skeleton, ankleName, ankleRole.c_str());
  } else {
    std::string tried;
    ankle = findByPatterns(skeleton, kAnklePatterns, left, &tried);
    if (ankle < 0) {
      throw FootJointError("cannot find the " + ankleRole +
                           " joint (tried, ignoring case and "
                           "separators: " +
                           tried + "; joints: " + jointList(skeleton) +
                           "): name it in a foot mapping");
    }
  }
  if (!toeName.empty()) {
    toe = findNamed(skeleton, toeName, toeRole.c_str());
    return;
  }
  toe = findByPatterns(skeleton, kToePatterns, left, nullptr);
  // A toe must lie below the ankle in the hierarchy; a same-named joint elsewhere is not it.
  if (toe >= 0) {
    int walk = skeleton.joint(toe).parent;
    while (walk >= 0 && walk != ankle) walk = skeleton.joint(walk).parent;
    if (walk != ankle) toe = -1;
  }
  if (toe >= 0) return;
  const std::vector<int> children = skeleton.children(ankle);
  if (!children.empty()) {
    toe = children.front();
    const Joint& child = skeleton.joint(toe);
    warnings.push_back("no " + toeRole + " joint by name; using '" +
                       (child.name.empty() ? std::string("end site") : child.name) +
                       "', the child of '" + skeleton.joint(ankle).name + "'");
  } else {
    toe = ankle;
    warnings.push_back("no " + toeRole + " joint; contacts of the " + side +
                       " foot use the ankle '" + skeleton.joint(ankle).name + "' alone");
  }
}

// Whether the joint found as the ankle is a heel by its name ("LeftHeel", "l_heel"): the heel
// itself, which the heel-strike rule then follows (FootJoints::leftHeel).
bool isHeel(const Skeleton& skeleton, int joint, bool left) {
  const std::string name = normalize(skeleton.joint(joint).name);
  for (const std::string_view pattern : {"{W}heel", "{S}heel", "heel{S}", "heel{W}"}) {
    if (name == expand(pattern, left)) return true;
  }
  return false;
}

}  // namespace

FootJoints findFootJoints(const Skeleton& skeleton, const FootJointNames& names) {
  FootJoints joints;
  resolveSide(skeleton, true, names.leftAnkle, names.leftToe, joints.leftAnkle, joints.leftToe,
              joints.warnings);
  resolveSide(skeleton, false, names.rightAnkle, names.rightToe, joints.rightAnkle, joints.rightToe,
              joints.warnings);
  if (isHeel(skeleton, joints.leftAnkle, true)) joints.leftHeel = joints.leftAnkle;
  if (isHeel(skeleton, joints.rightAnkle, false)) joints.rightHeel = joints.rightAnkle;
  if (joints.leftAnkle == joints.rightAnkle) {
    throw FootJointError("the left and right ankle resolve to the same joint '" +
                         skeleton.joint(joints.leftAnkle).name + "'");
  }
  return joints;
}

}  // namespace stepgraph
