// BVH reader. The header is small and parsed with a line-aware tokenizer; the frame data is the
// bulk of every file and goes through a hand-written pointer scanner (fast_float for numbers,
// one pass, no iostreams, no per-line allocation), converting each frame to quaternions as it
// is read.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "FastMath.h"
#include "LoadCommon.h"
#include "TextScan.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Rotation.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {

namespace {

using detail::isBlank;
using detail::isEol;
using detail::tokenAt;

const char* const kChannelList = "Xposition Yposition Zposition Xrotation Yrotation Zrotation";

// Where one joint's channels sit in a frame line, precomputed so that the hot loop is a few
// indexed loads per joint.
struct JointLayout {
  int joint = 0;
  uint8_t rotationCount = 0;
  uint8_t positionCount = 0;
  uint8_t rotationAxis[3] = {0, 0, 0};
  uint8_t positionAxis[3] = {0, 0, 0};
  int rotationValue[3] = {0, 0, 0};
  int rotationSlot[3] = {0, 0, 0};  // index into FrameConverter's sin/cos arrays
  int positionValue[3] = {0, 0, 0};
};

struct Header {
  Skeleton skeleton;  // in file units
  std::vector<JointLayout> layouts;
  std::vector<int> rotationValues;  // frame-line index of every rotation channel, in order
  int channelCount = 0;
  int framesDeclared = 0;
  int framesLine = 0;
  double frameTimeS = 0.0;
  int frameTimeLine = 0;
  const char* data = nullptr;  // first byte after the Frame Time line
  int dataLine = 0;            // line number of `data`
};

class BvhParser {
 public:
  BvhParser(std::string_view text, const std::string& file) : tok_(text), file_(file) {}

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ParseError(file_, line, message);
  }

  Header parseHeader();

 private:
  double readNumber(const char* what);
  double readValue(const char* what);
  void parseJointBody(int jointIndex, int openLine);
  std::string jointName(std::string_view keyword, bool& braceOnLine);

  detail::Tokenizer tok_;
  const std::string& file_;
  std::vector<Joint> joints_;
};

double BvhParser::readNumber(const char* what) {
  if (!tok_.skipSpace()) fail(tok_.line(), std::string("unexpected end of file, expected ") + what);
  const char* p = tok_.position();
  double value = 0.0;
  const char* after = detail::scanDouble(p, tok_.end(), value);
  if (!after || (after < tok_.end() && !detail::isSpace(*after))) {
    fail(tok_.line(), std::string("expected ") + what + ", found " + tokenAt(p, tok_.end()));
  }
  if (!std::isfinite(value)) {
    fail(tok_.line(), std::string("expected ") + what + ", found " + tokenAt(p, tok_.end()) +
                          " (NaN and infinity are not allowed)");
  }
  tok_.reset(after, tok_.line());
  return value;
}

// A number of the model (an OFFSET value): also within limits().valueMagnitude, beyond which
// positions and speeds computed from it stop being finite.
double BvhParser::readValue(const char* what) {
  const int line = tok_.line();
  const char* p = tok_.position();
  const double value = readNumber(what);
  if (std::abs(value) > limits().valueMagnitude) {
    fail(line, std::string("expected ") + what + ", found " + tokenAt(p, tok_.end()) +
                   ", beyond any plausible motion " + limitHint("value_magnitude"));
  }
  return value;
}

// The name after ROOT/JOINT is the rest of the line (names may hold spaces and colons); a
// trailing "{" on the same line opens the block.
std::string BvhParser::jointName(std::string_view keyword, bool& braceOnLine) {
  const int line = tok_.line();
  std::string_view name = tok_.restOfLine();
  braceOnLine = false;
  // "JOINT Chest {" opens the block; "JOINT a{" is a joint called "a{".
  if (name == "{" ||
      (name.size() >= 2 && name.back() == '{' && detail::isBlank(name[name.size() - 2]))) {
    braceOnLine = true;
    name.remove_suffix(1);
    name = detail::trim(name);
  }
  if (name.empty()) fail(line, "expected a joint name after " + std::string(keyword));
  return std::string(name);
}

Header BvhParser::parseHeader() {
  Header header;
  std::string_view token = tok_.next();
  if (token.empty()) fail(0, "empty file, expected a BVH file starting with HIERARCHY");
  if (!detail::equalsIgnoreCase(token, "HIERARCHY")) {
    fail(tok_.line(),
         "expected HIERARCHY at the start of a BVH file, found '" + std::string(token) + "'");
  }
  token = tok_.next();
  if (token.empty()) fail(tok_.line(), "unexpected end of file, expected ROOT <name>");
  if (!detail::equalsIgnoreCase(token, "ROOT")) {
    fail(tok_.line(), "expected ROOT <name>, found '" + std::string(token) + "'");
  }
  const int rootLine = tok_.line();
  bool brace = false;
  Joint root;
  root.name = jointName("ROOT", brace);
  joints_.push_back(root);
  if (!brace) {
    token = tok_.next();
    if (token != "{") {
      fail(tok_.line(),
           "expected '{' after ROOT " + root.name + ", found " +
               (token.empty() ? std::string("end of file") : "'" + std::string(token) + "'"));
    }
  }
  parseJointBody(0, rootLine);

  // After the root's block: MOTION. A second ROOT is a second skeleton, which the model (one
  // skeleton per motion) cannot hold.
  token = tok_.next();
  if (detail::equalsIgnoreCase(token, "ROOT")) {
    fail(tok_.line(), "several ROOTs: a second skeleton starts here (first ROOT at line " +
                          std::to_string(rootLine) +
                          "); expected MOTION, stepgraph reads one skeleton per file");
  }
  if (token.empty())
    fail(tok_.line(), "unexpected end of file, expected MOTION after the hierarchy");
  if (!detail::equalsIgnoreCase(token, "MOTION")) {
    fail(tok_.line(), "expected MOTION after the hierarchy, found '" + std::string(token) + "'");
  }

  token = tok_.next();
  double frames = 0.0;
  if (token.empty()) fail(tok_.line(), "unexpected end of file, expected 'Frames: <count>'");
  header.framesLine = tok_.line();
  if (token.size() > 7 && detail::equalsIgnoreCase(token.substr(0, 7), "Frames:")) {
    // "Frames:149" without a blank
    tok_.reset(token.data() + 7, tok_.line());
    frames = readNumber("a frame count after 'Frames:'");
  } else if (detail::equalsIgnoreCase(token, "Frames:")) {
    frames = readNumber("a frame count after 'Frames:'");
  } else {
    fail(tok_.line(),
         "expected 'Frames: <count>' after MOTION, found '" + std::string(token) + "'");
  }
  if (frames > static_cast<double>(limits().frames)) {
    const std::string count =
        frames < 1e15 ? std::to_string(static_cast<long long>(frames)) : generalText(frames);
    fail(header.framesLine,
         "'Frames: " + count + "' declares too many frames " + limitHint("frames"));
  }
  if (frames < 0 || frames != std::floor(frames) || frames > std::numeric_limits<int>::max() / 2) {
    fail(header.framesLine, "expected a whole, non-negative frame count after 'Frames:'");
  }
  if (frames == 0) fail(header.framesLine, "'Frames: 0': expected at least one frame");
  header.framesDeclared = static_cast<int>(frames);

  token = tok_.next();
  const int timeLine = tok_.line();
  if (token.empty()) {
    fail(timeLine, "unexpected end of file, expected 'Frame Time: <seconds>' after 'Frames:'");
  }
  if (!detail::equalsIgnoreCase(token, "Frame") ||
      !detail::equalsIgnoreCase(tok_.peek().substr(0, 5), "Time:")) {
    fail(timeLine, "missing Frame Time: expected 'Frame Time: <seconds>' after 'Frames:', found '" +
                       std::string(token) + "'");
  }
  const std::string_view timeToken = tok_.next();
  if (timeToken.size() > 5) tok_.reset(timeToken.data() + 5, tok_.line());
  if (tok_.atEndOfLine()) fail(timeLine, "expected a number of seconds after 'Frame Time:'");
  header.frameTimeS = readNumber("a number of seconds after 'Frame Time:'");
  header.frameTimeLine = timeLine;
  if (!tok_.atEndOfLine()) {
    fail(timeLine, "expected the end of the line after the frame time, found " +
                       tokenAt(tok_.position(), tok_.end()));
  }
  // Data starts on the next line.
  const char* p = tok_.position();
  int line = tok_.line();
  if (p < tok_.end()) {
    p = detail::skipEol(p, tok_.end());
    ++line;
  }
  header.data = p;
  header.dataLine = line;

  for (const Joint& joint : joints_) header.skeleton.addJoint(joint);
  header.channelCount = 0;
  for (size_t j = 0; j < joints_.size(); ++j) {
    const Joint& joint = joints_[j];
    if (joint.channels.empty()) continue;
    JointLayout layout;
    layout.joint = static_cast<int>(j);
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const int value = header.channelCount + static_cast<int>(c);
      const int axis = static_cast<int>(joint.channels[c]) % 3;
      if (isRotation(joint.channels[c])) {
        layout.rotationAxis[layout.rotationCount] = static_cast<uint8_t>(axis);
        layout.rotationSlot[layout.rotationCount] = static_cast<int>(header.rotationValues.size());
        header.rotationValues.push_back(value);
        layout.rotationValue[layout.rotationCount++] = value;
      } else {
        layout.positionAxis[layout.positionCount] = static_cast<uint8_t>(axis);
        layout.positionValue[layout.positionCount++] = value;
      }
    }
    header.channelCount += static_cast<int>(joint.channels.size());
    header.layouts.push_back(layout);
  }
  if (header.channelCount == 0) {
    fail(rootLine, "the skeleton has no channels: expected CHANNELS in at least the ROOT");
  }
  return header;
}

// Parses the inside of a joint block up to and including its '}', iteratively (a stack instead
// of recursion: a hostile file cannot overflow the call stack).
void BvhParser::parseJointBody(int rootIndex, int rootOpenLine) {
  struct Open {
    int joint;
    int openLine;
    bool hasOffset;
    bool hasChannels;
    int endSites;
  };
  std::vector<Open> stack{{rootIndex, rootOpenLine, false, false, 0}};
  while (!stack.empty()) {
    Open& top = stack.back();
    Joint& joint = joints_[static_cast<size_t>(top.joint)];
    const std::string_view token = tok_.next();
    const int line = tok_.line();
    const std::string kind = joint.isEndSite
                                 ? "End Site of " + joints_[static_cast<size_t>(joint.parent)].name
                                 : "joint '" + joint.name + "'";
    if (token.empty()) {
      fail(line, "unexpected end of file inside " + kind + " (opened at line " +
                     std::to_string(top.openLine) + "): expected '}'");
    }
    // Keywords in any case: "End site", "OFFSET" and "Offset" all occur in the wild.
    auto is = [&token](std::string_view keyword) {
      return detail::equalsIgnoreCase(token, keyword);
    };
    if (is("OFFSET")) {
      if (top.hasOffset) fail(line, "second OFFSET in " + kind + ": expected one");
      for (int axis = 0; axis < 3; ++axis) {
        static const char* const kWhat[3] = {"the OFFSET's x value", "the OFFSET's y value",
                                             "the OFFSET's z value"};
        joint.restOffsetM[axis] = readValue(kWhat[axis]);
      }
      top.hasOffset = true;
    } else if (is("CHANNELS")) {
      if (joint.isEndSite) fail(line, "CHANNELS in an End Site: expected only OFFSET");
      if (top.hasChannels) fail(line, "second CHANNELS in " + kind + ": expected one");
      const double count = readNumber("a channel count after CHANNELS");
      if (count < 0 || count > 6 || count != std::floor(count)) {
        fail(line,
             "expected a channel count from 0 to 6 after CHANNELS, found " + std::to_string(count));
      }
      unsigned seen = 0;
      for (int c = 0; c < static_cast<int>(count); ++c) {
        const std::string_view name = tok_.next();
        const auto channel = channelFromName(name);
        if (!channel) {
          fail(tok_.line(),
               "expected " + std::to_string(static_cast<int>(count)) + " channel names (" +
                   kChannelList + "), found " +
                   (name.empty() ? std::string("end of file") : "'" + std::string(name) + "'"));
        }
        const unsigned bit = 1u << static_cast<unsigned>(*channel);
        if (seen & bit) {
          fail(tok_.line(), "channel " + std::string(name) + " listed twice in " + kind +
                                ": expected each channel at most once");
        }
        seen |= bit;
        joint.channels.push_back(*channel);
      }
      top.hasChannels = true;
    } else if (is("JOINT")) {
      if (joint.isEndSite) fail(line, "JOINT inside an End Site: expected only OFFSET");
      bool brace = false;
      Joint child;
      child.name = jointName("JOINT", brace);
      child.parent = top.joint;
      if (!brace) {
        const std::string_view open = tok_.next();
        if (open != "{") {
          fail(tok_.line(),
               "expected '{' after JOINT " + child.name + ", found " +
                   (open.empty() ? std::string("end of file") : "'" + std::string(open) + "'"));
        }
      }
      detail::checkSkeletonSize(file_, line, static_cast<long long>(joints_.size()) + 1,
                                static_cast<long long>(stack.size()) + 1);
      joints_.push_back(std::move(child));
      stack.push_back({static_cast<int>(joints_.size()) - 1, line, false, false, 0});
    } else if (is("End")) {
      if (joint.isEndSite) fail(line, "End Site inside an End Site: expected only OFFSET");
      std::string_view rest = tok_.restOfLine();
      bool brace = false;
      if (!rest.empty() && rest.back() == '{') {
        brace = true;
        rest.remove_suffix(1);
        rest = detail::trim(rest);
      }
      if (!detail::equalsIgnoreCase(rest, "Site")) {
        fail(line, "expected 'End Site', found 'End " + std::string(rest) + "'");
      }
      if (!brace) {
        const std::string_view open = tok_.next();
        if (open != "{") {
          fail(tok_.line(),
               "expected '{' after End Site, found " +
                   (open.empty() ? std::string("end of file") : "'" + std::string(open) + "'"));
        }
      }
      Joint site;
      const int parent = top.joint;
      site.parent = parent;
      site.isEndSite = true;
      const std::string& parentName = joints_[static_cast<size_t>(parent)].name;
      ++top.endSites;
      site.name = parentName + "_End" + (top.endSites > 1 ? std::to_string(top.endSites) : "");
      detail::checkSkeletonSize(file_, line, static_cast<long long>(joints_.size()) + 1,
                                static_cast<long long>(stack.size()) + 1);
      joints_.push_back(std::move(site));
      stack.push_back({static_cast<int>(joints_.size()) - 1, line, false, false, 0});
    } else if (token == "}") {
      if (!top.hasOffset) {
        fail(line, kind + " (opened at line " + std::to_string(top.openLine) +
                       ") has no OFFSET: expected 'OFFSET x y z'");
      }
      stack.pop_back();
    } else if (is("ROOT")) {
      fail(line, "several ROOTs: ROOT inside " + kind + "; expected JOINT, End Site or '}'");
    } else {
      fail(line, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in " + kind + ", found '" +
                     std::string(token) + "'");
    }
  }
}

// Joint names must be unique for name-based lookups (mirroring, foot detection): generated
// End Site names can collide with real joints, so they get a numeric suffix.
void makeNamesUnique(Skeleton& skeleton, std::vector<std::string>& warnings) {
  // Hash sets keep this linear: a hostile file may repeat one name thousands of times.
  std::unordered_set<std::string> used;
  std::unordered_map<std::string, int> nextSuffix;
  for (const Joint& joint : skeleton.joints()) used.insert(joint.name);
  std::unordered_set<std::string> seen;
  int reported = 0;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    Joint& joint = skeleton.joint(j);
    if (seen.insert(joint.name).second) continue;
    const std::string base = joint.name;
    int& n = nextSuffix.emplace(base, 2).first->second;
    std::string candidate;
    do {
      candidate = base + "_" + std::to_string(n++);
    } while (used.count(candidate) > 0);
    used.insert(candidate);
    seen.insert(candidate);
    joint.name = candidate;
    if (!joint.isEndSite && reported++ < 5) {
      warnings.push_back("joint name '" + base + "' is used more than once; this one is called '" +
                         joint.name + "'");
    }
  }
}

// (w, x, y, z) * (c, s e_axis): the product with one BVH channel's axis quaternion.
inline void multiplyAxis(double& w, double& x, double& y, double& z, int axis, double s, double c) {
  double nw, nx, ny, nz;
  switch (axis) {
    case 0:
      nw = w * c - x * s;
      nx = x * c + w * s;
      ny = y * c + z * s;
      nz = z * c - y * s;
      break;
    case 1:
      nw = w * c - y * s;
      nx = x * c - z * s;
      ny = y * c + w * s;
      nz = z * c + x * s;
      break;
    default:
      nw = w * c - z * s;
      nx = x * c + y * s;
      ny = y * c - x * s;
      nz = z * c + w * s;
      break;
  }
  w = nw;
  x = nx;
  y = ny;
  z = nz;
}

// Turns one frame line's values into local rotations and translations. The sin/cos of all
// rotation channels are computed first in one batch (vectorised), then combined per joint in
// channel order (BVH: the listed order is the matrix product order, R = R1 * R2 * R3).
class FrameConverter {
 public:
  explicit FrameConverter(const Header& header)
      : layouts_(header.layouts),
        rotationValues_(header.rotationValues),
        degrees_(header.rotationValues.size()),
        sin_(header.rotationValues.size()),
        cos_(header.rotationValues.size()) {}

  void convert(const double* values, double scaleM, Eigen::Vector3d* translations,
               Eigen::Quaterniond* rotations) {
    const int m = static_cast<int>(rotationValues_.size());
    for (int i = 0; i < m; ++i) {
      degrees_[static_cast<size_t>(i)] = values[rotationValues_[static_cast<size_t>(i)]];
    }
    detail::sinCosHalfDegrees(degrees_.data(), m, sin_.data(), cos_.data());
    for (const JointLayout& layout : layouts_) {
      if (layout.rotationCount > 0) {
        const auto first = static_cast<size_t>(layout.rotationSlot[0]);
        double q[4] = {cos_[first], 0.0, 0.0, 0.0};
        q[1 + layout.rotationAxis[0]] = sin_[first];
        for (int r = 1; r < layout.rotationCount; ++r) {
          const auto slot = static_cast<size_t>(layout.rotationSlot[r]);
          multiplyAxis(q[0], q[1], q[2], q[3], layout.rotationAxis[r], sin_[slot], cos_[slot]);
        }
        rotations[layout.joint] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      }
      for (int p = 0; p < layout.positionCount; ++p) {
        translations[layout.joint][layout.positionAxis[p]] =
            values[layout.positionValue[p]] * scaleM;
      }
    }
  }

 private:
  const std::vector<JointLayout>& layouts_;
  const std::vector<int>& rotationValues_;
  std::vector<double> degrees_, sin_, cos_;
};

// Lines after the declared frames, for the warning: how many, where, and of how many values.
struct ExtraLines {
  int count = 0;
  int firstLine = 0, lastLine = 0;
  int fewest = std::numeric_limits<int>::max(), most = 0;

  void add(int line, int values) {
    if (count++ == 0) firstLine = line;
    lastLine = line;
    fewest = std::min(fewest, values);
    most = std::max(most, values);
  }

  std::string warning(int declared, int framesLine, int channels) const {
    const std::string lines = count == 1 ? "1 line" : std::to_string(count) + " lines";
    const std::string where =
        count == 1 ? "line " + std::to_string(firstLine)
                   : "lines " + std::to_string(firstLine) + "-" + std::to_string(lastLine);
    const std::string length =
        fewest == most ? std::to_string(most) + " values"
                       : std::to_string(fewest) + " to " + std::to_string(most) + " values";
    std::string text = "'Frames: " + std::to_string(declared) + "' (line " +
                       std::to_string(framesLine) + ") declares " + std::to_string(declared) +
                       " frames, and the MOTION block has " + lines + " more (" + where + ", " +
                       length + (count == 1 ? "" : " each") + "; a frame has " +
                       std::to_string(channels) + "): read the " + std::to_string(declared) +
                       " declared frames, ignored the extra " + (count == 1 ? "line" : "lines");
    if (fewest == channels && most == channels) {
      text +=
          " (if they are frames, correct the count: 'Frames: " + std::to_string(declared + count) +
          "')";
    }
    return text;
  }
};

// The frame time to use (the file's or the override), checked.
double chosenFrameTime(const BvhParser& parser, const Header& header,
                       const std::string& displayName, const LoadOptions& options) {
  if (options.frameTimeS > 0.0) return options.frameTimeS;  // checked by checkLoadOptions
  if (!(header.frameTimeS > 0.0)) {
    parser.fail(header.frameTimeLine, "Frame Time must be a positive number of seconds, found " +
                                          std::to_string(header.frameTimeS) +
                                          " (override with --frame-time)");
  }
  // A frame time beyond the limits makes resampling ask for millions of frames (50000 s per
  // frame: 1.2 GB from a 300-byte file), or is a typo.
  detail::checkFrameTime(displayName, header.frameTimeLine, header.frameTimeS,
                         "'Frame Time: " + generalText(header.frameTimeS) + "'");
  return header.frameTimeS;
}

// The MOTION block's lines, scanned in one piece (readBvhText) or piece by piece as the file is
// read (readBvh): each frame line goes straight into the motion's compact storage. A piece
// ends after a line end, so every line scan() sees is whole, except the file's last.
class FrameScanner {
 public:
  FrameScanner(const BvhParser& parser, Header& header, std::vector<std::string> warnings,
               const std::string& displayName, const LoadOptions& options, std::uint64_t inputBytes,
               std::uint64_t dataBytes)
      : parser_(parser),
        header_(header),
        warnings_(std::move(warnings)),
        displayName_(displayName),
        options_(options),
        frameTimeS_(chosenFrameTime(parser, header, displayName, options)),
        inputBytes_(inputBytes),
        values_(static_cast<size_t>(header.channelCount)),
        tokenStarts_(static_cast<size_t>(header.channelCount)),
        tokenEnds_(static_cast<size_t>(header.channelCount)),
        converter_(header),
        line_(header.dataLine),
        lastDataLine_(header.frameTimeLine) {
    // Every frame line needs at least one character and one separator per value; a Frames:
    // count beyond that cannot be right, so nothing is allocated for it (the scan still finds
    // and reports the exact problem).
    plausible_ = static_cast<std::uint64_t>(header.framesDeclared) <=
                 dataBytes / (2 * static_cast<std::uint64_t>(header.channelCount)) + 1;
  }

  int line() const { return line_; }

  // Scans the lines of [p, end); `end` is the end of the file's text, or of a piece that ends
  // after a line end.
  void scan(const char* p, const char* const end) {
    const int n = header_.channelCount;
    const int declared = header_.framesDeclared;
    const double maxMagnitude = limits().valueMagnitude;
    while (p < end) {
      const char* q = p;
      while (q < end && isBlank(*q)) ++q;
      if (q == end) break;
      if (isEol(*q)) {  // blank line
        p = detail::skipEol(q, end);
        ++line_;
        continue;
      }
      if (frame_ >= declared) {
        // Lines after the declared frames: one frame too many (an exporter's off-by-one), or
        // what some tools append (Second Life keyframe rows of 8-11 numbers). The declared
        // frames are the motion; the rest is counted for the warning, not read.
        const char* e = q;
        int tokens = 0;
        while (e < end && !isEol(*e)) {
          ++tokens;
          while (e < end && !isBlank(*e) && !isEol(*e)) ++e;
          while (e < end && isBlank(*e)) ++e;
        }
        extra_.add(line_, tokens);
        p = e < end ? detail::skipEol(e, end) : e;
        ++line_;
        continue;
      }
      // Where the line's values are first, then each value (lineTokens: the values are then
      // read independently of each other); the checks in the order of the values.
      double* v = values_.data();
      const char* eol = end;
      const int tokens = detail::lineTokens(q, end, n, tokenStarts_.data(), tokenEnds_.data(), eol);
      for (int c = 0; c < n; ++c) {
        if (c >= tokens) {
          parser_.fail(line_, "expected " + std::to_string(n) + " values in frame line " +
                                  std::to_string(frame_) + " (one per channel), found " +
                                  std::to_string(c) +
                                  (eol == end ? " (the file ends mid-frame: truncated?)" : ""));
        }
        const char* token = tokenStarts_[static_cast<size_t>(c)];
        const char* after = detail::scanDecimal(token, end, v[c]);
        if (after != tokenEnds_[static_cast<size_t>(c)]) {
          parser_.fail(line_, "expected a number for value " + std::to_string(c + 1) + " of " +
                                  std::to_string(n) + " in frame line " + std::to_string(frame_) +
                                  ", found " + tokenAt(token, end));
        }
        // One comparison rejects NaN, infinity and values beyond any plausible motion.
        if (!(std::abs(v[c]) <= maxMagnitude)) {
          parser_.fail(line_, "expected a finite number for value " + std::to_string(c + 1) +
                                  " of " + std::to_string(n) + " in frame line " +
                                  std::to_string(frame_) + ", found " + tokenAt(token, end) +
                                  (std::isfinite(v[c]) ? " " + limitHint("value_magnitude")
                                                       : std::string(" (NaN and infinity are not "
                                                                     "allowed)")));
        }
      }
      if (tokens > n) {
        parser_.fail(line_, "expected " + std::to_string(n) + " values in frame line " +
                                std::to_string(frame_) + " (one per channel), found " +
                                std::to_string(tokens));
      }
      q = eol;
      if (frame_ == 0 && plausible_) start();
      if (plausible_) {
        converter_.convert(values_.data(), 1.0, frameTranslations_.data(), frameRotations_.data());
        motion_.appendFrame(frameTranslations_.data(), frameRotations_.data());
      }
      ++frame_;
      lastDataLine_ = line_;
      if (q < end) {
        p = detail::skipEol(q, end);
        ++line_;
      } else {
        p = q;
      }
    }
  }

  // After the last line: the declared frames must all have been there.
  Motion finish() {
    const int declared = header_.framesDeclared;
    if (frame_ < declared) {
      parser_.fail(lastDataLine_, "the file ends after " + std::to_string(frame_) +
                                      " frame lines, expected " + std::to_string(declared) +
                                      " ('Frames: " + std::to_string(declared) + "' at line " +
                                      std::to_string(header_.framesLine) + "): truncated file?");
    }
    if (extra_.count > 0) {
      warnings_.push_back(extra_.warning(declared, header_.framesLine, header_.channelCount));
    }
    MotionSource& source = motion_.source();
    source.fileFrameCount = declared;
    source.path = displayName_;
    source.format = "bvh";
    source.warnings = std::move(warnings_);
    detail::applyAxesAndUnit(motion_, detail::chooseAxesAndUnit(motion_, options_));
    if (options_.frameTimeS > 0.0 && header_.frameTimeS > 0.0 &&
        std::abs(options_.frameTimeS - header_.frameTimeS) > 1e-9) {
      source.warnings.push_back("frame time " + std::to_string(options_.frameTimeS) +
                                " s overrides the file's " + std::to_string(header_.frameTimeS) +
                                " s");
    }
    detail::finishLoad(motion_, options_, displayName_);
    return std::move(motion_);
  }

 private:
  // At the first frame line: the motion's storage, once.
  void start() {
    const int jointCount = header_.skeleton.jointCount();
    detail::checkMotionSize(displayName_, header_.framesLine, header_.framesDeclared, jointCount,
                            static_cast<size_t>(inputBytes_));
    // Read in file units and axes: the up axis and the unit are chosen from the whole motion
    // once it is read (applyAxesAndUnit scales it: the same products as scaling here).
    motion_ = Motion(header_.skeleton, frameTimeS_, 0);
    motion_.reserveFrames(header_.framesDeclared);
    // One frame in doubles, reused: the slots no channel writes keep the rest offset (or no
    // rotation), and each frame goes straight into the motion's compact storage, written once
    // (no default fill of the whole motion first).
    frameTranslations_.resize(static_cast<size_t>(jointCount));
    for (int j = 0; j < jointCount; ++j)
      frameTranslations_[static_cast<size_t>(j)] = header_.skeleton.joint(j).restOffsetM;
    frameRotations_.assign(static_cast<size_t>(jointCount), Eigen::Quaterniond::Identity());
  }

  const BvhParser& parser_;
  Header& header_;
  std::vector<std::string> warnings_;
  const std::string& displayName_;
  const LoadOptions& options_;
  double frameTimeS_;
  std::uint64_t inputBytes_;
  bool plausible_ = false;
  std::vector<double> values_;
  std::vector<const char*> tokenStarts_, tokenEnds_;  // of the frame line being read
  FrameConverter converter_;
  Motion motion_;
  std::vector<Eigen::Vector3d> frameTranslations_;
  std::vector<Eigen::Quaterniond> frameRotations_;
  int line_;
  int frame_ = 0;
  int lastDataLine_;
  ExtraLines extra_;
};

// Where a piece of text may be cut so that every line before the cut is whole: after its last
// line end, but never between the '\r' and '\n' of a "\r\n" (a '\r' that ends the piece may be
// the first half). 0 when the piece holds no whole line.
size_t wholeLines(std::string_view piece) {
  size_t i = piece.size();
  while (i > 0) {
    const char c = piece[i - 1];
    if (c == '\n' || (c == '\r' && i < piece.size())) return i;
    --i;
  }
  return 0;
}

// Whether a line is the header's last, "Frame Time: <seconds>" (any case, blanks before).
bool isFrameTimeLine(std::string_view line) {
  size_t i = 0;
  while (i < line.size() && isBlank(line[i])) ++i;
  line.remove_prefix(i);
  if (line.size() < 6 || !detail::equalsIgnoreCase(line.substr(0, 5), "Frame") || !isBlank(line[5]))
    return false;
  i = 5;
  while (i < line.size() && isBlank(line[i])) ++i;
  return line.size() - i >= 4 && detail::equalsIgnoreCase(line.substr(i, 4), "Time");
}

[[noreturn]] void lineTooLong(const std::string& file, int line, size_t bytes) {
  throw ParseError(
      file, line,
      "line of more than " + std::to_string(bytes) + " bytes " + limitHint("line_bytes"));
}

}  // namespace

Motion readBvhText(std::string_view text, const std::string& displayName,
                   const LoadOptions& options) {
  detail::checkLoadOptions(options, displayName);
  detail::checkLineLengths(text, displayName);
  BvhParser parser(text, displayName);
  Header header = parser.parseHeader();
  std::vector<std::string> warnings;
  makeNamesUnique(header.skeleton, warnings);
  const char* const end = text.data() + text.size();
  FrameScanner frames(parser, header, std::move(warnings), displayName, options, text.size(),
                      static_cast<std::uint64_t>(end - header.data));
  frames.scan(header.data, end);
  return frames.finish();
}

Motion readBvh(const std::filesystem::path& path, const LoadOptions& options) {
  return readBvh(path, options, InputFile::kPieceBytes);
}

Motion readBvh(const std::filesystem::path& path, const LoadOptions& options,
               std::size_t pieceBytes) {
  const std::string displayName = path.string();
  detail::checkLoadOptions(options, displayName);
  pieceBytes = std::clamp<std::size_t>(pieceBytes, 1, InputFile::kPieceBytes);
  const std::uint64_t lineCap = limits().lineBytes;
  InputFile file(path);
  // The header, up to and including its "Frame Time:" line, read piece by piece; its lines are
  // checked against the line limit as they come, so that a file without line ends is refused
  // after line_bytes, not read whole.
  std::string head;
  size_t scanned = 0, headerEnd = std::string::npos;
  int line = 1;
  bool atEnd = false;
  while (headerEnd == std::string::npos && !atEnd) {
    atEnd = file.appendTo(head, pieceBytes) == 0;
    const size_t whole = atEnd ? head.size() : wholeLines(head);
    while (scanned < whole) {
      size_t e = scanned;
      while (e < whole && !isEol(head[e])) ++e;
      if (e - scanned > lineCap) lineTooLong(displayName, line, static_cast<size_t>(lineCap));
      const bool frameTime = isFrameTimeLine(std::string_view(head).substr(scanned, e - scanned));
      scanned = e < whole ? static_cast<size_t>(
                                detail::skipEol(head.data() + e, head.data() + whole) - head.data())
                          : e;
      ++line;
      if (frameTime) {
        headerEnd = scanned;
        break;
      }
    }
    if (headerEnd == std::string::npos && head.size() - scanned > lineCap)
      lineTooLong(displayName, line, static_cast<size_t>(lineCap));
  }
  // No "Frame Time:" line: the whole file is in `head`; the text reader says what is wrong.
  if (headerEnd == std::string::npos) return readBvhText(head, displayName, options);

  const std::string_view headerText(head.data(), headerEnd);
  BvhParser parser(headerText, displayName);
  Header header;
  try {
    header = parser.parseHeader();
  } catch (const ParseError&) {
    // A header the reader refuses: read as one text, for the very message readBvhText gives
    // (files this small or this wrong are not worth a second way of failing).
    return readBvhText(readFileText(path), displayName, options);
  }
  std::vector<std::string> warnings;
  makeNamesUnique(header.skeleton, warnings);
  FrameScanner frames(parser, header, std::move(warnings), displayName, options, file.size(),
                      file.size() > headerEnd ? file.size() - headerEnd : 0);
  // The frames: each piece scanned up to its last whole line, the rest carried to the next.
  std::string data = head.substr(headerEnd);
  head.clear();
  head.shrink_to_fit();
  for (;;) {
    const size_t whole = atEnd ? data.size() : wholeLines(data);
    detail::checkLineLengths(std::string_view(data).substr(0, whole), displayName, frames.line());
    frames.scan(data.data(), data.data() + whole);
    data.erase(0, whole);
    if (atEnd) break;
    if (data.size() > lineCap)
      lineTooLong(displayName, frames.line(), static_cast<size_t>(lineCap));
    atEnd = file.appendTo(data, pieceBytes) == 0;
  }
  return frames.finish();
}

}  // namespace stepgraph::io
