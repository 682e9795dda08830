// Acclaim ASF (skeleton) + AMC (motion) reader, as used by the CMU Graphics Lab database.
//
// Mapping onto the BVH-style model (joints at bone starts, offsets and rotations in
// world-aligned rest frames):
//   * every bone is a joint at the bone's start; its rest offset is the parent bone's vector
//     (direction * length; zero for children of the root); leaf bones get an end site
//     "<bone>_End" at their own vector;
//   * a bone's local rotation is C * M * C^-1, C the bone's `axis` rotation and M its dof
//     rotations, both applied in their listed order (the first listed is applied first, so
//     "rx ry rz" gives M = Rz * Ry * Rx, as the Acclaim spec and CMU's viewer do);
//   * translation dofs (tx ty tz) move the joint by C * t from its rest offset; the length dof
//     `l` stretches the bone, moving its children along its direction;
//   * the root's translation comes from TX TY TZ (replacing :root position), its rotation is
//     C * M * C^-1 with C from :root orientation in the :root axis order.
// Joint channels record the dofs in BVH form: translations first, then rotations in reversed
// dof order, because BVH lists rotations in matrix product order (so the CMU root's
// "RX RY RZ" becomes "Zrotation Yrotation Xrotation", exactly what the CMU BVH conversion has).

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "FastMath.h"
#include "LoadCommon.h"
#include "TextScan.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/Units.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {

namespace {

using detail::isBlank;
using detail::isEol;

enum class Dof : unsigned char { rx, ry, rz, tx, ty, tz, l };

std::optional<Dof> dofFromName(std::string_view name) {
  const std::string n = toLower(name);
  if (n == "rx") return Dof::rx;
  if (n == "ry") return Dof::ry;
  if (n == "rz") return Dof::rz;
  if (n == "tx") return Dof::tx;
  if (n == "ty") return Dof::ty;
  if (n == "tz") return Dof::tz;
  if (n == "l") return Dof::l;
  return std::nullopt;
}
bool isRotationDof(Dof d) {
  return d <= Dof::rz;
}
bool isTranslationDof(Dof d) {
  return d >= Dof::tx && d <= Dof::tz;
}
int dofAxis(Dof d) {
  return static_cast<int>(d) % 3;
}

struct AsfBone {
  std::string name;
  int line = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0.0;
  Eigen::Vector3d axisAngles = Eigen::Vector3d::Zero();  // about x, y, z (ASF angle unit)
  AxisOrder axisOrder{0, 1, 2};
  std::vector<Dof> dofs;
  bool hasDirection = false;
  bool hasLength = false;
  int parent = -1;  // index into bones, -1 = the root
  std::vector<int> children;
};

struct Asf {
  double lengthUnit = 0.0;  // :units length (0 = not given)
  bool degrees = true;
  std::vector<Dof> rootOrder{Dof::tx, Dof::ty, Dof::tz, Dof::rx, Dof::ry, Dof::rz};
  AxisOrder rootAxis{0, 1, 2};
  Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
  Eigen::Vector3d rootOrientation = Eigen::Vector3d::Zero();
  std::vector<AsfBone> bones;
  std::vector<int> rootChildren;
};

// Splits text into lines (any line ending) and lines into whitespace-separated tokens.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}
  bool next(std::string_view& line) {
    if (p_ >= end_) return false;
    const char* start = p_;
    while (p_ < end_ && !isEol(*p_)) ++p_;
    line = {start, static_cast<size_t>(p_ - start)};
    if (p_ < end_) p_ = detail::skipEol(p_, end_);
    ++number_;
    return true;
  }
  int number() const { return number_; }
  /// Peeks at the next line without consuming it.
  bool peek(std::string_view& line) const {
    LineReader copy = *this;
    return copy.next(line);
  }

 private:
  const char* p_;
  const char* end_;
  int number_ = 0;
};

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && detail::isSpace(line[i])) ++i;
    if (i >= line.size()) break;
    const size_t start = i;
    while (i < line.size() && !detail::isSpace(line[i])) ++i;
    out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::string_view stripComment(std::string_view line) {
  const size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

class AsfParser {
 public:
  AsfParser(std::string_view text, const std::string& file) : lines_(text), file_(file) {}
  Asf parse();

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ParseError(file_, line, message);
  }
  double number(std::string_view token, const std::string& what) const;
  Eigen::Vector3d vector3(const std::vector<std::string_view>& t, size_t first,
                          const std::string& what) const;
  void parseUnits();
  void parseRoot();
  void parseBones();
  void parseHierarchy();
  void skipSection();
  bool nextContentLine(std::string_view& line, std::vector<std::string_view>& t);
  bool nextIsKeyword();

  LineReader lines_;
  const std::string& file_;
  Asf asf_;
  std::unordered_map<std::string, int> boneLines_;  // bone name -> its 'begin' line
};

double AsfParser::number(std::string_view token, const std::string& what) const {
  double value = 0.0;
  const char* end = token.data() + token.size();
  const char* after = detail::scanDouble(token.data(), end, value);
  if (!after || after != end) {
    fail(lines_.number(), "expected " + what + ", found '" + std::string(token) + "'");
  }
  if (!std::isfinite(value)) {
    fail(lines_.number(), "expected " + what + ", found '" + std::string(token) +
                              "' (NaN and infinity are not allowed)");
  }
  if (std::abs(value) > limits().valueMagnitude) {
    fail(lines_.number(), "expected " + what + ", found '" + std::string(token) +
                              "', beyond any plausible skeleton " + limitHint("value_magnitude"));
  }
  return value;
}

Eigen::Vector3d AsfParser::vector3(const std::vector<std::string_view>& t, size_t first,
                                   const std::string& what) const {
  if (t.size() < first + 3) {
    fail(lines_.number(), "expected 3 numbers after '" + std::string(t[0]) + "' (" + what +
                              "), found " + std::to_string(t.size() - first));
  }
  return {number(t[first], what + " x"), number(t[first + 1], what + " y"),
          number(t[first + 2], what + " z")};
}

// Next line with content (comments and blank lines skipped); false at the end of the text.
bool AsfParser::nextContentLine(std::string_view& line, std::vector<std::string_view>& t) {
  while (lines_.next(line)) {
    t = tokens(stripComment(line));
    if (!t.empty()) return true;
  }
  return false;
}

// True when the next content line starts a new ':' section (or the text ends).
bool AsfParser::nextIsKeyword() {
  LineReader probe = lines_;
  std::string_view line;
  while (probe.next(line)) {
    const auto t = tokens(stripComment(line));
    if (t.empty()) continue;
    return t[0].front() == ':';
  }
  return true;
}

void AsfParser::skipSection() {
  std::string_view line;
  std::vector<std::string_view> t;
  while (!nextIsKeyword()) nextContentLine(line, t);
}

void AsfParser::parseUnits() {
  std::string_view line;
  std::vector<std::string_view> t;
  while (!nextIsKeyword()) {
    nextContentLine(line, t);
    const std::string key = toLower(t[0]);
    if (t.size() < 2) fail(lines_.number(), "expected a value after '" + std::string(t[0]) + "'");
    if (key == "length") {
      asf_.lengthUnit = number(t[1], "a length unit after 'length'");
      if (!(asf_.lengthUnit > 0.0)) {
        fail(lines_.number(), "expected a positive length unit, found '" + std::string(t[1]) + "'");
      }
    } else if (key == "angle") {
      const std::string unit = toLower(t[1]);
      if (unit == "deg" || unit == "degree" || unit == "degrees") {
        asf_.degrees = true;
      } else if (unit == "rad" || unit == "radian" || unit == "radians") {
        asf_.degrees = false;
      } else {
        fail(lines_.number(),
             "expected 'angle deg' or 'angle rad', found '" + std::string(t[1]) + "'");
      }
    }  // mass and others do not affect kinematics
  }
}

void AsfParser::parseRoot() {
  std::string_view line;
  std::vector<std::string_view> t;
  while (!nextIsKeyword()) {
    nextContentLine(line, t);
    const std::string key = toLower(t[0]);
    if (key == "order") {
      asf_.rootOrder.clear();
      unsigned seen = 0;
      for (size_t i = 1; i < t.size(); ++i) {
        const auto dof = dofFromName(t[i]);
        if (!dof || *dof == Dof::l) {
          fail(lines_.number(),
               "expected root channels (TX TY TZ RX RY RZ) after 'order', found '" +
                   std::string(t[i]) + "'");
        }
        const unsigned bit = 1u << static_cast<unsigned>(*dof);
        if (seen & bit)
          fail(lines_.number(), "root channel '" + std::string(t[i]) + "' listed twice");
        seen |= bit;
        asf_.rootOrder.push_back(*dof);
      }
    } else if (key == "axis") {
      if (t.size() < 2 || !parseAxisOrder(t[1], asf_.rootAxis)) {
        fail(lines_.number(), "expected a rotation order such as XYZ after 'axis', found '" +
                                  (t.size() < 2 ? std::string() : std::string(t[1])) + "'");
      }
    } else if (key == "position") {
      asf_.rootPosition = vector3(t, 1, "root position");
    } else if (key == "orientation") {
      asf_.rootOrientation = vector3(t, 1, "root orientation");
    }
  }
}

void AsfParser::parseBones() {
  std::string_view line;
  std::vector<std::string_view> t;
  while (!nextIsKeyword()) {
    nextContentLine(line, t);
    if (toLower(t[0]) != "begin") {
      fail(lines_.number(),
           "expected 'begin' to start a bone in :bonedata, found '" + std::string(t[0]) + "'");
    }
    AsfBone bone;
    bone.line = lines_.number();
    // A key the bone gives twice: the second would override (name, direction, length, axis)
    // or extend (dof: `dof rx` then `dof rz rx` gave the channels rx rz rx, which no BVH
    // reader accepts) the first. Either way the file is not what it says: an error.
    std::map<std::string, int> keyLines;
    bool ended = false;
    while (!ended) {
      if (nextIsKeyword() || !nextContentLine(line, t)) {
        fail(lines_.number(), "bone starting at line " + std::to_string(bone.line) +
                                  " has no 'end': expected 'end'");
      }
      const std::string key = toLower(t[0]);
      if (key == "name" || key == "direction" || key == "length" || key == "axis" || key == "dof") {
        const auto [at, first] = keyLines.emplace(key, lines_.number());
        if (!first) {
          fail(lines_.number(), "'" + key + "' given again in the bone starting at line " +
                                    std::to_string(bone.line) + " (first at line " +
                                    std::to_string(at->second) + "): expected it once per bone");
        }
      }
      if (key == "end") {
        ended = true;
      } else if (key == "name") {
        if (t.size() < 2) fail(lines_.number(), "expected a bone name after 'name'");
        bone.name = std::string(t[1]);
      } else if (key == "direction") {
        bone.direction = vector3(t, 1, "bone direction");
        bone.hasDirection = true;
      } else if (key == "length") {
        if (t.size() < 2) fail(lines_.number(), "expected a number after 'length'");
        bone.length = number(t[1], "a bone length");
        if (bone.length < 0) fail(lines_.number(), "expected a non-negative bone length");
        bone.hasLength = true;
      } else if (key == "axis") {
        bone.axisAngles = vector3(t, 1, "bone axis");
        if (t.size() < 5 || !parseAxisOrder(t[4], bone.axisOrder)) {
          fail(lines_.number(),
               "expected a rotation order such as XYZ after the 3 axis angles, "
               "found '" +
                   (t.size() < 5 ? std::string() : std::string(t[4])) + "'");
        }
      } else if (key == "dof") {
        unsigned seen = 0;
        for (size_t i = 1; i < t.size(); ++i) {
          const auto dof = dofFromName(t[i]);
          if (!dof) {
            fail(lines_.number(),
                 "expected dof names (rx ry rz tx ty tz l), found '" + std::string(t[i]) + "'");
          }
          const unsigned bit = 1u << static_cast<unsigned>(*dof);
          if (seen & bit) fail(lines_.number(), "dof '" + std::string(t[i]) + "' listed twice");
          seen |= bit;
          bone.dofs.push_back(*dof);
        }
      } else if (key == "begin") {
        fail(lines_.number(), "'begin' inside the bone starting at line " +
                                  std::to_string(bone.line) + ": expected 'end' first");
      }
      // id, limits (and their continuation lines), bodymass, cofmass: not needed for motion
    }
    if (bone.name.empty()) fail(bone.line, "bone has no 'name': expected 'name <bone>'");
    if (!bone.hasDirection) fail(bone.line, "bone '" + bone.name + "' has no 'direction'");
    if (!bone.hasLength) fail(bone.line, "bone '" + bone.name + "' has no 'length'");
    const double norm = bone.direction.norm();
    if (norm > 0.0) {
      bone.direction /= norm;  // CMU directions are unit vectors up to print precision
    } else if (bone.length > 0.0) {
      fail(bone.line, "bone '" + bone.name + "' has a zero direction: expected a non-zero vector");
    }
    if (toLower(bone.name) == "root") {
      fail(bone.line, "bone named 'root': the name is reserved for the :root section");
    }
    // A hash map keeps this linear: a hostile file may hold thousands of bones.
    if (const auto it = boneLines_.find(bone.name); it != boneLines_.end()) {
      fail(bone.line, "bone '" + bone.name + "' defined twice (first at line " +
                          std::to_string(it->second) + ")");
    }
    // Every bone is a joint, and a leaf bone one more (its end site), besides the root.
    detail::checkSkeletonSize(file_, bone.line, static_cast<long long>(asf_.bones.size()) + 2, 0);
    boneLines_.emplace(bone.name, bone.line);
    asf_.bones.push_back(std::move(bone));
  }
}

void AsfParser::parseHierarchy() {
  std::string_view line;
  std::vector<std::string_view> t;
  if (nextIsKeyword() || !nextContentLine(line, t) || toLower(t[0]) != "begin") {
    fail(lines_.number(), "expected 'begin' after :hierarchy");
  }
  std::unordered_map<std::string_view, int> index;
  for (size_t b = 0; b < asf_.bones.size(); ++b) index[asf_.bones[b].name] = static_cast<int>(b);
  std::vector<int> assignedLine(asf_.bones.size(), 0);
  for (;;) {
    if (nextIsKeyword() || !nextContentLine(line, t)) {
      fail(lines_.number(), "unexpected end of :hierarchy: expected 'end'");
    }
    if (toLower(t[0]) == "end") break;
    int parent = -1;
    if (t[0] != "root") {
      const auto it = index.find(t[0]);
      if (it == index.end()) {
        fail(lines_.number(), "unknown bone '" + std::string(t[0]) +
                                  "' in :hierarchy: expected a bone from :bonedata or root");
      }
      parent = it->second;
    }
    for (size_t i = 1; i < t.size(); ++i) {
      const auto it = index.find(t[i]);
      if (it == index.end()) {
        fail(lines_.number(), "unknown bone '" + std::string(t[i]) +
                                  "' in :hierarchy: expected a bone from :bonedata");
      }
      const int child = it->second;
      if (assignedLine[static_cast<size_t>(child)] != 0) {
        fail(lines_.number(), "bone '" + std::string(t[i]) + "' already has a parent (line " +
                                  std::to_string(assignedLine[static_cast<size_t>(child)]) + ")");
      }
      if (child == parent)
        fail(lines_.number(), "bone '" + std::string(t[i]) + "' is its own parent");
      assignedLine[static_cast<size_t>(child)] = lines_.number();
      asf_.bones[static_cast<size_t>(child)].parent = parent;
      if (parent < 0) {
        asf_.rootChildren.push_back(child);
      } else {
        asf_.bones[static_cast<size_t>(parent)].children.push_back(child);
      }
    }
  }
}

Asf AsfParser::parse() {
  std::string_view line;
  std::vector<std::string_view> t;
  bool sawBones = false, sawHierarchy = false, sawContent = false;
  while (nextContentLine(line, t)) {
    sawContent = true;
    const std::string key = toLower(t[0]);
    if (key[0] != ':') {
      fail(lines_.number(),
           "expected a ':' keyword (:units, :root, :bonedata, :hierarchy), found '" +
               std::string(t[0]) + "'");
    }
    if (key == ":units") {
      parseUnits();
    } else if (key == ":root") {
      parseRoot();
    } else if (key == ":bonedata") {
      parseBones();
      sawBones = true;
    } else if (key == ":hierarchy") {
      if (!sawBones) fail(lines_.number(), ":hierarchy before :bonedata: expected the bones first");
      parseHierarchy();
      sawHierarchy = true;
    } else {
      skipSection();  // :version, :name, :documentation, :skin, ...
    }
  }
  if (!sawContent) {
    fail(0, "empty file, expected an ASF skeleton (:units, :root, :bonedata, :hierarchy)");
  }
  if (!sawHierarchy) {
    fail(lines_.number(), "no :hierarchy section: expected ':hierarchy' with begin ... end");
  }
  return std::move(asf_);
}

// ---------------------------------------------------------------------------------------------

// Per model joint: where its dof values sit in a frame's value block and how to turn them into
// a local transform.
struct JointDofs {
  int joint = 0;
  int bone = -1;  // -1 for the root
  int firstValue = 0;
  std::vector<Dof> dofs;
  Eigen::Quaterniond c = Eigen::Quaterniond::Identity();  // axis rotation C
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double lengthUnits = 0.0;
  std::vector<int> childJoints;  // for the `l` dof
};

struct AsfModel {
  Skeleton skeleton;  // file units
  std::vector<JointDofs> joints;
  std::unordered_map<std::string_view, int> dofIndexByName;  // bone name -> index in joints
  std::vector<std::string_view> ignoredBones;                // not reached by :hierarchy
  std::vector<std::string> warnings;
  int valueCount = 0;
  double angleToRad = kDegToRad;
};

Eigen::Quaterniond axisFrame(const Eigen::Vector3d& anglesXyz, const AxisOrder& order,
                             double toRad) {
  // Applied in the listed order: "XYZ" gives C = Rz * Ry * Rx.
  Eigen::Quaterniond c = Eigen::Quaterniond::Identity();
  for (int axis : order) c = axisRotation(axis, anglesXyz[axis] * toRad) * c;
  return c;
}

std::vector<Channel> channelsOf(const std::vector<Dof>& dofs) {
  std::vector<Channel> channels;
  for (Dof d : dofs) {
    if (isTranslationDof(d)) channels.push_back(static_cast<Channel>(dofAxis(d)));
  }
  for (auto it = dofs.rbegin(); it != dofs.rend(); ++it) {
    if (isRotationDof(*it)) channels.push_back(static_cast<Channel>(3 + dofAxis(*it)));
  }
  return channels;
}

AsfModel buildModel(const Asf& asf, const std::string& file) {
  AsfModel model;
  model.angleToRad = asf.degrees ? kDegToRad : 1.0;
  Joint root;
  root.name = "root";
  root.restOffsetM = asf.rootPosition;
  root.channels = channelsOf(asf.rootOrder);
  model.skeleton.addJoint(root);
  JointDofs rootDofs;
  rootDofs.joint = 0;
  rootDofs.dofs = asf.rootOrder;
  rootDofs.c = axisFrame(asf.rootOrientation, asf.rootAxis, model.angleToRad);
  model.joints.push_back(rootDofs);
  model.valueCount = static_cast<int>(asf.rootOrder.size());

  // Depth first from the root so that a written BVH lists joints in the same order.
  struct Item {
    int bone;
    int parentJoint;
    long long depth;  // the root is 0
  };
  std::vector<Item> stack;
  for (auto it = asf.rootChildren.rbegin(); it != asf.rootChildren.rend(); ++it)
    stack.push_back({*it, 0, 1});
  std::vector<int> jointOfBone(asf.bones.size(), -1);
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const AsfBone& bone = asf.bones[static_cast<size_t>(item.bone)];
    // End sites sit one level below their bone.
    detail::checkSkeletonSize(file, bone.line, model.skeleton.jointCount() + 2, item.depth + 1);
    Joint joint;
    joint.name = bone.name;
    joint.parent = item.parentJoint;
    if (bone.parent >= 0) {
      const AsfBone& parent = asf.bones[static_cast<size_t>(bone.parent)];
      joint.restOffsetM = parent.direction * parent.length;
    }
    joint.channels = channelsOf(bone.dofs);
    const int j = model.skeleton.addJoint(joint);
    jointOfBone[static_cast<size_t>(item.bone)] = j;
    JointDofs dofs;
    dofs.joint = j;
    dofs.bone = item.bone;
    dofs.dofs = bone.dofs;
    dofs.c = axisFrame(bone.axisAngles, bone.axisOrder, model.angleToRad);
    dofs.direction = bone.direction;
    dofs.lengthUnits = bone.length;
    if (!bone.dofs.empty()) {
      dofs.firstValue = model.valueCount;
      model.valueCount += static_cast<int>(bone.dofs.size());
    }
    model.joints.push_back(std::move(dofs));
    if (bone.children.empty()) {
      Joint site;
      site.name = bone.name + "_End";
      site.parent = j;
      site.isEndSite = true;
      site.restOffsetM = bone.direction * bone.length;
      model.skeleton.addJoint(site);
    }
    for (auto it = bone.children.rbegin(); it != bone.children.rend(); ++it)
      stack.push_back({*it, j, item.depth + 1});
  }
  for (size_t b = 0; b < asf.bones.size(); ++b) {
    if (jointOfBone[b] >= 0) continue;
    // Bones the hierarchy never reaches from the root cannot be placed: reported, left out,
    // and their AMC lines skipped.
    model.ignoredBones.push_back(asf.bones[b].name);
    model.warnings.push_back("bone '" + asf.bones[b].name + "' (line " +
                             std::to_string(asf.bones[b].line) +
                             ") is not reached from the root in :hierarchy and is ignored");
  }
  for (size_t k = 0; k < model.joints.size(); ++k) {
    JointDofs& dofs = model.joints[k];
    if (dofs.bone >= 0)
      model.dofIndexByName[asf.bones[static_cast<size_t>(dofs.bone)].name] = static_cast<int>(k);
  }
  // Children of each joint (for the `l` dof), found from the skeleton.
  for (JointDofs& dofs : model.joints) {
    if (std::find(dofs.dofs.begin(), dofs.dofs.end(), Dof::l) == dofs.dofs.end()) continue;
    dofs.childJoints = model.skeleton.children(dofs.joint);
  }
  return model;
}

// Applies one frame's dof values (file units, ASF/AMC angle unit) to a motion frame.
void applyFrame(const AsfModel& model, const double* values, double angleToRad, double scaleM,
                Motion& motion, int frame) {
  for (const JointDofs& dofs : model.joints) {
    if (dofs.dofs.empty()) continue;
    const double* v = values + dofs.firstValue;
    Eigen::Quaterniond m = Eigen::Quaterniond::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    bool translated = false;
    double stretch = 0.0;
    for (size_t k = 0; k < dofs.dofs.size(); ++k) {
      const Dof d = dofs.dofs[k];
      if (isRotationDof(d)) {
        if (v[k] != 0.0) m = axisRotation(dofAxis(d), v[k] * angleToRad) * m;
      } else if (isTranslationDof(d)) {
        t[dofAxis(d)] = v[k];
        translated = true;
      } else {
        stretch = v[k];
      }
    }
    const int j = dofs.joint;
    motion.setLocalRotation(frame, j, dofs.c * m * dofs.c.conjugate());
    const Eigen::Vector3d& rest = motion.skeleton().joint(j).restOffsetM;
    if (dofs.bone < 0) {
      // Root: absolute translation for the channels present, rest position for the others.
      Eigen::Vector3d p = rest;
      for (size_t k = 0; k < dofs.dofs.size(); ++k) {
        if (isTranslationDof(dofs.dofs[k])) p[dofAxis(dofs.dofs[k])] = v[k] * scaleM;
      }
      motion.setLocalTranslationM(frame, j, p);
    } else if (translated) {
      motion.setLocalTranslationM(frame, j, rest + dofs.c * (t * scaleM));
    }
    if (stretch != 0.0) {
      for (int child : dofs.childJoints) {
        motion.setLocalTranslationM(
            frame, child,
            motion.skeleton().joint(child).restOffsetM + dofs.direction * (stretch * scaleM));
      }
    }
  }
}

// AMC frames: every frame's dof values in one block of model.valueCount numbers.
struct AmcData {
  std::vector<double> values;
  int frames = 0;
  std::vector<std::string> warnings;
};

AmcData parseAmc(std::string_view text, const std::string& file, const AsfModel& model,
                 const Asf& asf, double& angleToRad, size_t inputBytes) {
  AmcData data;
  const double maxMagnitude = limits().valueMagnitude;
  const int n = model.valueCount;
  const char* p = text.data();
  const char* const end = p + text.size();
  int line = 0;
  bool fullySpecified = false;
  int currentFrameLine = 0;
  long long lastFrameNumber = 0;
  std::vector<int> seenLine(model.joints.size(), 0);
  std::vector<double> previous(static_cast<size_t>(n), 0.0);
  bool warnedMissing = false;
  bool warnedGap = false;
  // Frames up to this count are known to fit every bound (checkMotionSize): checking each frame
  // line costs system calls (the run's memory) and made the AMC read 5 times slower.
  long long framesKnownToFit = 0;
  int bonesWithDofs = 0;
  for (const JointDofs& d : model.joints) bonesWithDofs += d.dofs.empty() ? 0 : 1;

  auto fail = [&](int at, const std::string& message) -> void {
    throw ParseError(file, at, message);
  };
  // Checks that the frame just finished named every bone with dofs.
  auto closeFrame = [&](bool atEnd) {
    if (data.frames == 0) return;
    double* block =
        data.values.data() + static_cast<size_t>(data.frames - 1) * static_cast<size_t>(n);
    for (size_t k = 0; k < model.joints.size(); ++k) {
      const JointDofs& d = model.joints[k];
      if (d.dofs.empty() || seenLine[k] != 0) continue;
      const std::string bone = d.bone < 0 ? "root" : asf.bones[static_cast<size_t>(d.bone)].name;
      if (fullySpecified) {
        fail(atEnd ? line : currentFrameLine,
             "frame " + std::to_string(lastFrameNumber) + " (line " +
                 std::to_string(currentFrameLine) + ") has no line for bone '" + bone +
                 "': expected all " + std::to_string(bonesWithDofs) +
                 " bones with dofs (:FULLY-SPECIFIED)" +
                 (atEnd ? "; the file may be truncated" : ""));
      }
      std::copy(previous.begin() + d.firstValue,
                previous.begin() + d.firstValue + static_cast<std::ptrdiff_t>(d.dofs.size()),
                block + d.firstValue);
      if (!warnedMissing) {
        data.warnings.push_back(
            "frame " + std::to_string(lastFrameNumber) + " (line " +
            std::to_string(currentFrameLine) + ") has no line for bone '" + bone +
            "'; it keeps the previous frame's values (further gaps not reported)");
        warnedMissing = true;
      }
    }
    std::copy(block, block + n, previous.begin());
  };

  while (p < end) {
    // One line: [p, eol)
    const char* eol = p;
    while (eol < end && !isEol(*eol)) ++eol;
    ++line;
    const char* q = p;
    p = eol < end ? detail::skipEol(eol, end) : eol;
    while (q < eol && isBlank(*q)) ++q;
    if (q == eol || *q == '#') continue;
    if (*q == ':') {
      const std::string_view key = detail::trim({q, static_cast<size_t>(eol - q)});
      if (detail::equalsIgnoreCase(key, ":FULLY-SPECIFIED")) fullySpecified = true;
      if (detail::equalsIgnoreCase(key, ":DEGREES")) angleToRad = kDegToRad;
      if (detail::equalsIgnoreCase(key, ":RADIANS")) angleToRad = 1.0;
      continue;
    }
    const char* tokenEnd = q;
    while (tokenEnd < eol && !isBlank(*tokenEnd)) ++tokenEnd;
    const std::string_view name{q, static_cast<size_t>(tokenEnd - q)};
    const char* rest = tokenEnd;
    while (rest < eol && isBlank(*rest)) ++rest;
    if (rest == eol &&
        std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      // A frame number.
      closeFrame(false);
      if (name.size() > 12) fail(line, "frame number '" + std::string(name) + "' is too large");
      const long long number = std::stoll(std::string(name));
      if (data.frames > 0 && number <= lastFrameNumber) {
        fail(line, "frame number " + std::to_string(number) + " after frame " +
                       std::to_string(lastFrameNumber) + ": expected increasing frame numbers");
      }
      if (data.frames > 0 && number != lastFrameNumber + 1 && !warnedGap) {
        data.warnings.push_back("frame numbers jump from " + std::to_string(lastFrameNumber) +
                                " to " + std::to_string(number) + " at line " +
                                std::to_string(line) + "; frames are taken as consecutive");
        warnedGap = true;
      }
      lastFrameNumber = number;
      currentFrameLine = line;
      ++data.frames;
      // Frames without bone lines are legal (values carry over), so a small file can declare
      // very many: bound the memory by the input size.
      if (data.frames > framesKnownToFit) {
        // Every bound grows with the frame count, so room for twice the frames now covers the
        // frames until then; near a bound, check this frame alone so that the error names the
        // first frame line over it.
        try {
          detail::checkMotionSize(file, line, 2 * data.frames, model.skeleton.jointCount(),
                                  inputBytes);
          framesKnownToFit = 2 * data.frames;
        } catch (const ParseError&) {
          detail::checkMotionSize(file, line, data.frames, model.skeleton.jointCount(), inputBytes);
        }
      }
      data.values.resize(static_cast<size_t>(data.frames) * static_cast<size_t>(n), 0.0);
      std::fill(seenLine.begin(), seenLine.end(), 0);
      continue;
    }
    if (data.frames == 0) {
      fail(line,
           "expected a frame number line before bone values, found '" + std::string(name) + "'");
    }
    int k = -1;
    if (name == "root") {
      k = 0;
    } else {
      const auto it = model.dofIndexByName.find(name);
      if (it == model.dofIndexByName.end() &&
          std::find(model.ignoredBones.begin(), model.ignoredBones.end(), name) !=
              model.ignoredBones.end()) {
        continue;
      }
      if (it == model.dofIndexByName.end()) {
        fail(line, "unknown bone '" + std::string(name) +
                       "': expected a bone of the ASF skeleton or a frame number");
      }
      k = it->second;
    }
    const JointDofs& dofs = model.joints[static_cast<size_t>(k)];
    if (seenLine[static_cast<size_t>(k)] != 0) {
      fail(line, "bone '" + std::string(name) + "' appears twice in frame " +
                     std::to_string(lastFrameNumber) + " (first at line " +
                     std::to_string(seenLine[static_cast<size_t>(k)]) + ")");
    }
    seenLine[static_cast<size_t>(k)] = line;
    double* v = data.values.data() + static_cast<size_t>(data.frames - 1) * static_cast<size_t>(n) +
                dofs.firstValue;
    const int expected = static_cast<int>(dofs.dofs.size());
    int count = 0;
    const char* s = rest;
    while (s < eol) {
      if (count >= expected) {
        int extra = 0;
        while (s < eol) {
          ++extra;
          while (s < eol && !isBlank(*s)) ++s;
          while (s < eol && isBlank(*s)) ++s;
        }
        fail(line, "expected " + std::to_string(expected) + " values for bone '" +
                       std::string(name) + "' (its dofs), found " +
                       std::to_string(expected + extra));
      }
      double value = 0.0;
      const char* after = detail::scanDecimal(s, eol, value);
      if (!after || (after < eol && !isBlank(*after))) {
        fail(line, "expected a number for value " + std::to_string(count + 1) + " of bone '" +
                       std::string(name) + "', found " + detail::tokenAt(s, eol));
      }
      // One comparison rejects NaN, infinity and values beyond any plausible motion.
      if (!(std::abs(value) <= maxMagnitude)) {
        fail(line, "expected a finite number for value " + std::to_string(count + 1) +
                       " of bone '" + std::string(name) + "', found " + detail::tokenAt(s, eol) +
                       (std::isfinite(value) ? " " + limitHint("value_magnitude")
                                             : std::string(" (NaN and infinity are not allowed)")));
      }
      v[count++] = value;
      s = after;
      while (s < eol && isBlank(*s)) ++s;
    }
    if (count < expected) {
      fail(line, "expected " + std::to_string(expected) + " values for bone '" + std::string(name) +
                     "' (its dofs), found " + std::to_string(count) +
                     (eol == end ? " (the file ends mid-frame: truncated?)" : ""));
    }
  }
  if (data.frames == 0)
    fail(line, "no frames: expected frame number lines followed by bone values");
  closeFrame(true);
  return data;
}

// A few of the motion's frames in file units and axes, spread evenly, for choosing the up axis
// and the unit (chooseAxesAndUnit); frame 0 included (its pose counts for the height). At most
// about 500,000 joint poses, whatever the skeleton.
Motion probeMotion(const AsfModel& model, const std::vector<double>& values, int frames,
                   double angleToRad) {
  const int joints = std::max(1, model.skeleton.jointCount());
  const int count = std::max(1, std::min({frames, 240, 500000 / joints}));
  Motion probe(model.skeleton, kDefaultAmcFrameTimeS, count);
  for (int k = 0; k < count; ++k) {
    const int f =
        count == 1
            ? 0
            : static_cast<int>(std::lround(static_cast<double>(k) * (frames - 1) / (count - 1)));
    applyFrame(model,
               values.data() + static_cast<size_t>(f) * static_cast<size_t>(model.valueCount),
               angleToRad, 1.0, probe, k);
  }
  return probe;
}

Motion buildMotion(const Asf& asf, const AsfModel& model, const std::vector<double>& values,
                   int frames, double angleToRad, const LoadOptions& options,
                   std::vector<std::string>& warnings) {
  // :units length L: lengths are in inches times L (CMU: L = 0.45).
  const double declaredScaleM = asf.lengthUnit > 0.0 ? 0.0254 / asf.lengthUnit : 0.0;
  const bool cmu = asf.lengthUnit > 0.0 && std::abs(asf.lengthUnit - 0.45) < 1e-9;
  const detail::AxesAndUnit choice = detail::chooseAxesAndUnit(
      probeMotion(model, values, frames, angleToRad), options, cmu ? kCmuUnitM : declaredScaleM,
      cmu ? "cmu" : (std::abs(asf.lengthUnit - 1.0) < 1e-12 ? "inch" : "asf"));
  Skeleton scaled = model.skeleton;
  for (int j = 0; j < scaled.jointCount(); ++j)
    scaled.joint(j).restOffsetM *= choice.unit.unitScaleM;
  const double frameTimeS = options.frameTimeS > 0.0 ? options.frameTimeS : kDefaultAmcFrameTimeS;
  // Each frame is built in a one-frame scratch reset to the rest pose (the joints without dofs,
  // and the children of a bone that stretches only in some frames, keep it) and appended: the
  // motion's frames are written once, with no default fill of the whole motion first.
  Motion motion(std::move(scaled), frameTimeS, 0);
  motion.reserveFrames(frames);
  Motion scratch(motion.skeleton(), frameTimeS, 1);
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < scratch.jointCount(); ++j) {
      scratch.setLocalTranslationM(0, j, scratch.skeleton().joint(j).restOffsetM);
      scratch.setLocalRotation(0, j, Eigen::Quaterniond::Identity());
    }
    applyFrame(model,
               values.data() + static_cast<size_t>(f) * static_cast<size_t>(model.valueCount),
               angleToRad, choice.unit.unitScaleM, scratch, 0);
    motion.appendFrameFrom(scratch, 0);
  }
  motion.source().fileFrameCount = frames;
  // Scaled here, frame by frame, as before: only the turn and the records are left.
  motion.source().warnings = warnings;
  detail::applyAxesAndUnit(motion, choice, /*scale=*/false);
  warnings = motion.source().warnings;
  return motion;
}

std::string defaultAsfName(const std::string& amcName) {
  std::filesystem::path p(amcName);
  p.replace_extension(".asf");
  return p.string();
}

}  // namespace

Motion readAsfAmcText(std::string_view asfText, std::string_view amcText,
                      const std::string& displayName, const LoadOptions& options,
                      const std::string& asfName) {
  const std::string skeletonName = asfName.empty() ? defaultAsfName(displayName) : asfName;
  detail::checkLoadOptions(options, displayName);
  detail::checkLineLengths(amcText, displayName);
  Asf asf;
  AsfModel model;
  try {
    detail::checkLineLengths(asfText, skeletonName);
    asf = AsfParser(asfText, skeletonName).parse();
    model = buildModel(asf, skeletonName);
  } catch (const ParseError& e) {
    // The skeleton's file and line, and the motion it was read for (the file the user gave).
    throw ParseError(e.file(), e.line(), e.message() + " (the skeleton of " + displayName + ")");
  }
  double angleToRad = model.angleToRad;
  AmcData data =
      parseAmc(amcText, displayName, model, asf, angleToRad, asfText.size() + amcText.size());
  detail::checkMotionSize(displayName, 0, data.frames, model.skeleton.jointCount(),
                          asfText.size() + amcText.size());
  std::vector<std::string> warnings = model.warnings;
  warnings.insert(warnings.end(), data.warnings.begin(), data.warnings.end());
  if (model.valueCount == 0) {
    // A skeleton without dofs still gets one (empty) value block per frame.
    data.values.assign(static_cast<size_t>(data.frames), 0.0);
  }
  Motion motion = buildMotion(asf, model, data.values, data.frames, angleToRad, options, warnings);
  MotionSource& source = motion.source();
  source.path = displayName;
  source.format = "asf/amc";
  source.warnings = std::move(warnings);
  detail::finishLoad(motion, options, displayName);
  return motion;
}

Motion readAsfText(std::string_view asfText, const std::string& displayName,
                   const LoadOptions& options) {
  detail::checkLoadOptions(options, displayName);
  detail::checkLineLengths(asfText, displayName);
  const Asf asf = AsfParser(asfText, displayName).parse();
  const AsfModel model = buildModel(asf, displayName);
  std::vector<std::string> warnings = model.warnings;
  std::vector<double> rest(static_cast<size_t>(std::max(1, model.valueCount)), 0.0);
  // The root's translation dofs at zero would move it to the origin; keep :root position.
  for (size_t k = 0; k < asf.rootOrder.size(); ++k) {
    if (isTranslationDof(asf.rootOrder[k])) rest[k] = asf.rootPosition[dofAxis(asf.rootOrder[k])];
  }
  Motion motion = buildMotion(asf, model, rest, 1, model.angleToRad, options, warnings);
  MotionSource& source = motion.source();
  source.path = displayName;
  source.format = "asf";
  source.warnings = std::move(warnings);
  source.warnings.push_back("skeleton only (an .asf holds no motion): one frame in the rest pose");
  detail::finishLoad(motion, options, displayName);
  return motion;
}

Motion readAsfAmc(const std::filesystem::path& asf, const std::filesystem::path& amc,
                  const LoadOptions& options) {
  const std::string asfText = readFileText(asf);
  const std::string amcText = readFileText(amc);
  return readAsfAmcText(asfText, amcText, amc.string(), options, asf.string());
}

Motion readAsf(const std::filesystem::path& asf, const LoadOptions& options) {
  const std::string text = readFileText(asf);
  return readAsfText(text, asf.string(), options);
}

}  // namespace stepgraph::io
