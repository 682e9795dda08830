// The constructed BVH shapes of WildBvh.h: a walker written number by number, in any axes.
#include "WildBvh.h"

#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace stepgraph::test {

namespace {

// Model -> file axes: a proper rotation (a signed permutation) taking the model's +Y to the
// file's up axis. Written out here on its own, not taken from the product.
Eigen::Matrix3d modelToFile(const std::string& up) {
  Eigen::Matrix3d m;
  if (up == "+Y") {
    m << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  } else if (up == "-Y") {
    m << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  } else if (up == "+Z") {  // file (x, -z, y): the walker faces -Y, as in Blender
    m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  } else if (up == "-Z") {
    m << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  } else if (up == "+X") {
    m << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  } else if (up == "-X") {
    m << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  } else {
    throw std::invalid_argument("WildBvh: unknown up axis " + up);
  }
  return m;
}

struct JointSpec {
  const char* name;
  int parent;
  Eigen::Vector3d offsetM;  // model axes
  bool endSite;
};

// Parents first. The soles are at height 0 when the legs hang straight; the head's end at 1.75.
const std::array<JointSpec, 12>& skeleton() {
  static const std::array<JointSpec, 12> joints = {{
      {"Hips", -1, {0, 0, 0}, false},
      {"LeftUpLeg", 0, {0.1, 0, 0}, false},
      {"LeftLeg", 1, {0, -0.45, 0}, false},
      {"LeftFoot", 2, {0, -0.43, 0}, false},
      {"", 3, {0, -0.07, 0.12}, true},
      {"RightUpLeg", 0, {-0.1, 0, 0}, false},
      {"RightLeg", 5, {0, -0.45, 0}, false},
      {"RightFoot", 6, {0, -0.43, 0}, false},
      {"", 7, {0, -0.07, 0.12}, true},
      {"Spine", 0, {0, 0.1, 0}, false},
      {"Head", 9, {0, 0.5, 0}, false},
      {"", 10, {0, 0.2, 0}, true},
  }};
  return joints;
}
constexpr int kJoints = 12;

// Per frame: the root's position and each joint's rotation about the lateral (model X) axis.
struct Pose {
  Eigen::Vector3d rootM;
  std::array<double, kJoints> swingDeg{};
};

Pose poseAt(const BvhShape& shape, int frame) {
  Pose pose;
  if (shape.tposeFirstFrame && frame == 0) {
    pose.rootM = {0, 0.95, 0};
    return pose;
  }
  const int walking = shape.tposeFirstFrame ? frame - 1 : frame;
  const double t = walking / shape.fps;
  const double phase = 2.0 * M_PI * t;  // one stride a second
  pose.rootM = {0.0, 0.95 + 0.02 * std::cos(2.0 * phase), 3.0 + shape.speedMps * t};
  const double swing = 25.0 * std::sin(phase);
  pose.swingDeg[1] = swing;                                 // LeftUpLeg
  pose.swingDeg[2] = 15.0 * (1.0 - std::cos(phase)) / 2.0;  // LeftLeg (knee)
  pose.swingDeg[5] = -swing;                                // RightUpLeg
  pose.swingDeg[6] = 15.0 * (1.0 + std::cos(phase)) / 2.0;  // RightLeg
  return pose;
}

Eigen::Matrix3d swingRotation(double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

std::array<Eigen::Vector3d, kJoints> positionsAt(const BvhShape& shape, int frame) {
  const Pose pose = poseAt(shape, frame);
  std::array<Eigen::Vector3d, kJoints> p;
  std::array<Eigen::Matrix3d, kJoints> world;
  const auto& joints = skeleton();
  for (int j = 0; j < kJoints; ++j) {
    const JointSpec& spec = joints[static_cast<size_t>(j)];
    if (spec.parent < 0) {
      p[0] = pose.rootM;
      world[0] = Eigen::Matrix3d::Identity();
      continue;
    }
    const auto parent = static_cast<size_t>(spec.parent);
    p[static_cast<size_t>(j)] = p[parent] + world[parent] * spec.offsetM;
    world[static_cast<size_t>(j)] =
        world[parent] * swingRotation(pose.swingDeg[static_cast<size_t>(j)]);
  }
  return p;
}

std::string cased(const BvhShape& shape, const std::string& keyword) {
  if (shape.keywordCase == "standard") return keyword;
  std::string out = keyword;
  if (shape.keywordCase == "lower") {
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  } else if (shape.keywordCase == "upper") {
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  } else if (shape.keywordCase == "mixed") {
    // What real files hold: "End site", "Offset", "XPosition", "Frame time:".
    if (keyword == "HIERARCHY") return "Hierarchy";
    if (keyword == "ROOT") return "Root";
    if (keyword == "JOINT") return "Joint";
    if (keyword == "End Site") return "End site";
    if (keyword == "OFFSET") return "Offset";
    if (keyword == "CHANNELS") return "Channels";
    if (keyword == "MOTION") return "Motion";
    if (keyword == "Frames:") return "frames:";
    if (keyword == "Frame Time:") return "Frame time:";
    if (keyword.size() == 9 && (keyword.find("position") == 1 || keyword.find("rotation") == 1)) {
      out[1] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[1])));
    }
  } else {
    throw std::invalid_argument("WildBvh: unknown keyword case " + shape.keywordCase);
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return buf;
}

}  // namespace

Eigen::Vector3d wildJointPositionM(const BvhShape& shape, const std::string& joint, int frame) {
  const auto& joints = skeleton();
  for (int j = 0; j < kJoints; ++j) {
    if (joint == joints[static_cast<size_t>(j)].name)
      return positionsAt(shape, frame)[static_cast<size_t>(j)];
  }
  throw std::invalid_argument("WildBvh: no joint " + joint);
}

Eigen::Vector3d wildJointPositionFile(const BvhShape& shape, const std::string& joint, int frame) {
  return modelToFile(shape.up) * wildJointPositionM(shape, joint, frame) * shape.unitsPerMetre;
}

std::string wildBvh(const BvhShape& shape) {
  const Eigen::Matrix3d m = modelToFile(shape.up);
  const double units = shape.unitsPerMetre;
  // The model's lateral axis X in the file: one file axis, maybe negated.
  const Eigen::Vector3d lateral = m.col(0);
  int lateralAxis = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(lateral[k]) > 0.5) lateralAxis = k;
  }
  const double lateralSign = lateral[lateralAxis];
  const std::string blank = shape.trailingBlanks ? " \t" : "";
  const std::string& nl = shape.eol;
  std::string out;
  auto line = [&](int depth, const std::string& text) {
    for (int d = 0; d < depth; ++d) out += shape.indent;
    out += text + blank + nl;
  };
  auto positionChannels = [&] {
    return cased(shape, "Xposition") + " " + cased(shape, "Yposition") + " " +
           cased(shape, "Zposition");
  };
  auto rotationChannels = [&] {
    std::string s;
    for (const char axis : shape.rotationOrder)
      s += (s.empty() ? "" : " ") + cased(shape, std::string(1, axis) + "rotation");
    return s;
  };
  auto offset = [&](const Eigen::Vector3d& o) {
    const Eigen::Vector3d f = m * o * units;
    return cased(shape, "OFFSET") + " " + number(f.x()) + " " + number(f.y()) + " " + number(f.z());
  };

  line(0, cased(shape, "HIERARCHY"));
  const auto& joints = skeleton();
  std::vector<int> depth(kJoints, 0);
  std::vector<int> open;  // joints whose block is open, innermost last
  for (int j = 0; j < kJoints; ++j) {
    const JointSpec& spec = joints[static_cast<size_t>(j)];
    const int parent = spec.parent;
    while (!open.empty() && open.back() != parent) {
      line(depth[static_cast<size_t>(open.back())], "}");
      open.pop_back();
    }
    const int d = parent < 0 ? 0 : depth[static_cast<size_t>(parent)] + 1;
    depth[static_cast<size_t>(j)] = d;
    if (spec.endSite) {
      line(d, cased(shape, "End Site"));
    } else {
      line(d, cased(shape, parent < 0 ? "ROOT" : "JOINT") + " " + shape.namePrefix + spec.name);
    }
    line(d, "{");
    line(d + 1, offset(spec.offsetM));
    if (!spec.endSite) {
      const bool positions = parent < 0 || shape.sixChannelJoints;
      const std::string channels = !positions ? rotationChannels()
                                   : (parent < 0 && shape.rootRotationFirst)
                                       ? rotationChannels() + " " + positionChannels()
                                       : positionChannels() + " " + rotationChannels();
      line(d + 1,
           cased(shape, "CHANNELS") + " " + std::to_string(positions ? 6 : 3) + " " + channels);
    }
    open.push_back(j);
  }
  while (!open.empty()) {
    line(depth[static_cast<size_t>(open.back())], "}");
    open.pop_back();
  }
  if (shape.trailingBlanks) out += nl;
  line(0, cased(shape, "MOTION"));
  line(0, cased(shape, "Frames:") + " " + std::to_string(shape.frames));
  line(0, cased(shape, "Frame Time:") + " " + number(1.0 / shape.fps));
  const int rows = shape.frames + shape.extraFrameRows;
  for (int f = 0; f < rows; ++f) {
    const Pose pose = poseAt(shape, f);
    std::string row;
    auto value = [&row](double v) { row += (row.empty() ? "" : " ") + number(v); };
    for (int j = 0; j < kJoints; ++j) {
      const JointSpec& spec = joints[static_cast<size_t>(j)];
      if (spec.endSite) continue;
      const bool positions = spec.parent < 0 || shape.sixChannelJoints;
      auto writePositions = [&] {
        const Eigen::Vector3d p = m * (spec.parent < 0 ? pose.rootM : spec.offsetM) * units;
        value(p.x());
        value(p.y());
        value(p.z());
      };
      auto writeRotations = [&] {
        for (const char axis : shape.rotationOrder) {
          const int k = axis - 'X';
          value(k == lateralAxis ? lateralSign * pose.swingDeg[static_cast<size_t>(j)] : 0.0);
        }
      };
      if (positions && !(spec.parent < 0 && shape.rootRotationFirst)) writePositions();
      writeRotations();
      if (positions && spec.parent < 0 && shape.rootRotationFirst) writePositions();
    }
    out += row + blank + nl;
  }
  for (const int n : shape.extraShortRows) {
    std::string row;
    for (int i = 0; i < n; ++i) row += (i ? " " : "") + std::to_string(i);
    out += row + nl;
  }
  return out;
}

}  // namespace stepgraph::test
