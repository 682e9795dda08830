// BVH writer: any motion of the model (BVH or ASF/AMC origin, synthesised) back to BVH text.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {

namespace {

class NumberWriter {
 public:
  NumberWriter(std::string& out, int precision) : out_(out), precision_(precision) {}
  void write(double value) {
    // Values within rounding noise of zero are written as 0 (quaternionToEuler returns e.g.
    // 1e-15 for an unused DOF); -0 also becomes 0.
    if (std::abs(value) < 1e-12) value = 0.0;
    writeExact(value);
  }
  /// Without the snap to zero: the frame time is never noise (1e-300 s written as 0 would
  /// not read back).
  void writeExact(double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                      std::chars_format::general, precision_);
    out_.append(buffer, result.ptr);
  }

 private:
  std::string& out_;
  int precision_;
};

struct JointPlan {
  AxisOrder rotationOrder{2, 1, 0};
  bool positions = false;
  bool endSite = false;
};

AxisOrder rotationOrderOf(const Joint& joint) {
  AxisOrder order{2, 1, 0};  // ZYX, as the CMU and most game exports use
  int count = 0;
  for (Channel c : joint.channels) {
    if (!isRotation(c)) continue;
    if (count < 3) order[static_cast<size_t>(count)] = static_cast<int>(c) % 3;
    ++count;
  }
  return count == 3 ? order : AxisOrder{2, 1, 0};
}

// A name the reader gives back unchanged: one line, trimmed, not ending in a " {" the reader
// would take for the opening brace, not empty.
std::string writableName(const std::string& name, int index) {
  std::string out = name;
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  const size_t first = out.find_first_not_of(" \t\f\v");
  if (first == std::string::npos) return "joint" + std::to_string(index);
  out = out.substr(first, out.find_last_not_of(" \t\f\v") - first + 1);
  if (out.back() == '{' &&
      (out.size() == 1 || std::isspace(static_cast<unsigned char>(out[out.size() - 2])))) {
    out += '_';
  }
  return out;
}

const char* axisRotationName(int axis) {
  static const char* const kNames[3] = {"Xrotation", "Yrotation", "Zrotation"};
  return kNames[axis];
}

}  // namespace

std::string bvhToString(const Motion& motion, const BvhWriteOptions& options) {
  // Written in the file's own axes: a Z-up file read (and turned +Y up) comes back Z-up.
  if (motion.source().fileUp != UpDirection{}) return bvhToString(inFileAxes(motion), options);
  const Skeleton& skeleton = motion.skeleton();
  const int jointCount = skeleton.jointCount();
  if (jointCount == 0) throw std::invalid_argument("bvhToString: the motion has no joints");
  if (motion.frameCount() == 0)
    throw std::invalid_argument("bvhToString: the motion has no frames");
  const double scaleM = options.unitScaleM > 0.0 ? options.unitScaleM : motion.source().unitScaleM;
  if (!(scaleM > 0.0)) throw std::invalid_argument("bvhToString: the unit scale must be positive");
  if (options.precision < 1 || options.precision > 17) {
    throw std::invalid_argument("bvhToString: precision must be 1..17 significant digits");
  }
  const double toUnits = 1.0 / scaleM;

  std::vector<std::vector<int>> children(static_cast<size_t>(jointCount));
  for (int j = 1; j < jointCount; ++j) {
    children[static_cast<size_t>(skeleton.joint(j).parent)].push_back(j);
  }

  std::vector<JointPlan> plans(static_cast<size_t>(jointCount));
  for (int j = 0; j < jointCount; ++j) {
    const Joint& joint = skeleton.joint(j);
    JointPlan& plan = plans[static_cast<size_t>(j)];
    plan.endSite = joint.isEndSite && children[static_cast<size_t>(j)].empty() && j != 0;
    plan.rotationOrder = rotationOrderOf(joint);
    plan.positions = j == 0;
    for (Channel c : joint.channels) plan.positions = plan.positions || !isRotation(c);
    if (!plan.positions) {
      // A translation that moves away from the rest offset (ASF `l` or `t*` dofs, synthesised
      // motions) needs position channels to survive the round trip.
      // Below the root a translation is stored in floats (Motion.h): within their rounding
      // (2^-24 per component, with margin) it is the rest offset.
      constexpr double kFloatRounding = 1.0 / (1 << 22);
      const double tolerance = kFloatRounding * std::max(1.0, joint.restOffsetM.norm());
      for (int f = 0; f < motion.frameCount() && !plan.positions; ++f) {
        plan.positions = (motion.localTranslationM(f, j) - joint.restOffsetM).norm() > tolerance;
      }
    }
    if (plan.endSite && plan.positions) plan.endSite = false;  // keep its motion as a JOINT
    if (plan.endSite) {
      // An End Site has no channels: only possible when it never rotates either (its
      // rotation does not move any position, but keep the data exact).
      for (int f = 0; f < motion.frameCount(); ++f) {
        if (motion.localRotation(f, j).angularDistance(Eigen::Quaterniond::Identity()) > 1e-12) {
          plan.endSite = false;
          break;
        }
      }
    }
  }

  std::string out;
  out.reserve(static_cast<size_t>(motion.frameCount()) * static_cast<size_t>(jointCount) * 40 +
              static_cast<size_t>(jointCount) * 120 + 256);
  NumberWriter number(out, options.precision);

  // Hierarchy, depth first; `order` records the joints in channel order for the frame lines.
  std::vector<int> order;
  struct Item {
    int joint;
    bool close;
  };
  std::vector<Item> stack{{0, false}};
  int depth = 0;
  // Indentation is for people and stops growing at kMaxIndentLevels tabs: the reader ignores
  // it, and a chain of 100,000 nested joints would otherwise need 5e9 tabs (2.5 GB of text).
  constexpr int kMaxIndentLevels = 32;
  auto indent = [&](int levels) {
    out.append(static_cast<size_t>(std::min(levels, kMaxIndentLevels)), '\t');
  };
  out += "HIERARCHY\n";
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const int j = item.joint;
    const JointPlan& plan = plans[static_cast<size_t>(j)];
    if (item.close) {
      --depth;
      indent(depth);
      out += "}\n";
      continue;
    }
    const Joint& joint = skeleton.joint(j);
    indent(depth);
    if (j == 0) {
      out += "ROOT " + writableName(joint.name, j) + "\n";
    } else if (plan.endSite) {
      out += "End Site\n";
    } else {
      out += "JOINT " + writableName(joint.name, j) + "\n";
    }
    indent(depth);
    out += "{\n";
    ++depth;
    indent(depth);
    out += "OFFSET ";
    const Eigen::Vector3d offset = joint.restOffsetM * toUnits;
    number.write(offset.x());
    out += ' ';
    number.write(offset.y());
    out += ' ';
    number.write(offset.z());
    out += '\n';
    if (!plan.endSite) {
      order.push_back(j);
      indent(depth);
      out += plan.positions ? "CHANNELS 6 Xposition Yposition Zposition" : "CHANNELS 3";
      for (int axis : plan.rotationOrder) {
        out += ' ';
        out += axisRotationName(axis);
      }
      out += '\n';
    }
    stack.push_back({j, true});
    const auto& kids = children[static_cast<size_t>(j)];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back({*it, false});
  }

  out += "MOTION\nFrames: " + std::to_string(motion.frameCount()) + "\nFrame Time: ";
  number.writeExact(motion.frameTimeS());
  out += '\n';
  for (int f = 0; f < motion.frameCount(); ++f) {
    bool first = true;
    for (int j : order) {
      const JointPlan& plan = plans[static_cast<size_t>(j)];
      if (plan.positions) {
        const Eigen::Vector3d t = motion.localTranslationM(f, j) * toUnits;
        for (int axis = 0; axis < 3; ++axis) {
          if (!first) out += ' ';
          first = false;
          number.write(t[axis]);
        }
      }
      const Eigen::Vector3d angles =
          quaternionToEuler(motion.localRotation(f, j), plan.rotationOrder) * kRadToDeg;
      for (int axis = 0; axis < 3; ++axis) {
        if (!first) out += ' ';
        first = false;
        number.write(angles[axis]);
      }
    }
    out += '\n';
  }
  return out;
}

void writeBvh(const Motion& motion, const std::filesystem::path& path,
              const BvhWriteOptions& options) {
  writeFileAtomic(path, bvhToString(motion, options));
}

}  // namespace stepgraph::io
