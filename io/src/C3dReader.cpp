// The C3D reader (C3d.h): header, parameters, 3D points, events and analog channels into a
// MarkerTake. Layout and number formats after the C3D format description of c3d.org; the
// quirks handled are those real writers produce (docs/c3d.md).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "C3dBinary.h"
#include "C3dParameters.h"
#include "LoadCommon.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::io {

namespace {

using c3d::Bytes;
using c3d::kBlockBytes;
using c3d::Parameters;
using c3d::Processor;

// Header words (1-based in the format description) as byte offsets.
constexpr size_t kPointsAt = 2;           // word 2: 3D points per frame
constexpr size_t kAnalogValuesAt = 4;     // word 3: analog values per frame, all channels
constexpr size_t kFirstFrameAt = 6;       // word 4
constexpr size_t kLastFrameAt = 8;        // word 5
constexpr size_t kScaleAt = 12;           // words 7-8
constexpr size_t kDataStartAt = 16;       // word 9
constexpr size_t kAnalogPerFrameAt = 18;  // word 10: analog samples per frame, per channel
constexpr size_t kRateAt = 20;            // words 11-12
constexpr size_t kEventKeyAt = 298;       // word 150: 12345 when 4-character labels follow
constexpr size_t kEventCountAt = 300;     // word 151
constexpr size_t kEventTimesAt = 304;     // words 153-188: 18 floats
constexpr size_t kEventFlagsAt = 376;     // words 189-197: 18 bytes
constexpr size_t kEventLabelsAt = 396;    // words 199-234: 18 x 4 characters
constexpr int kMaxHeaderEvents = 18;

struct Header {
  size_t parameterBlock = 0;
  std::uint16_t points = 0, analogValues = 0, firstFrame = 0, lastFrame = 0;
  float scale = 0.0f;
  std::uint16_t dataStart = 0, analogPerFrame = 0;
  float rate = 0.0f;
};

Header readHeader(const Bytes& b) {
  Header h;
  h.points = b.u16(kPointsAt, "the header");
  h.analogValues = b.u16(kAnalogValuesAt, "the header");
  h.firstFrame = b.u16(kFirstFrameAt, "the header");
  h.lastFrame = b.u16(kLastFrameAt, "the header");
  h.scale = b.f32(kScaleAt, "the header");
  h.dataStart = b.u16(kDataStartAt, "the header");
  h.analogPerFrame = b.u16(kAnalogPerFrameAt, "the header");
  h.rate = b.f32(kRateAt, "the header");
  return h;
}

std::string number(double v) {
  return generalText(v, 7);
}

// A count read from a parameter of any type (a float where an integer belongs, NaN, 1e30):
// NaN and negatives are 0, anything beyond `cap` is `cap` (the limits are checked later), and
// never an undefined conversion.
long long countOf(double v, long long cap = 1LL << 40) {
  if (!(v > 0.0)) return 0;
  if (v >= static_cast<double>(cap)) return cap;
  return static_cast<long long>(v);
}

// Metres per unit for a unit name as labs write it; 0 when unknown.
double unitScaleOf(const std::string& unit) {
  const std::string u = toLower(unit);
  if (u == "mm" || u == "millimeter" || u == "millimeters" || u == "millimetre" ||
      u == "millimetres")
    return 0.001;
  if (u == "cm" || u == "centimeter" || u == "centimeters" || u == "centimetre" ||
      u == "centimetres")
    return 0.01;
  if (u == "m" || u == "meter" || u == "meters" || u == "metre" || u == "metres") return 1.0;
  if (u == "in" || u == "inch" || u == "inches") return 0.0254;
  return 0.0;
}

const char* unitNameOf(double scale) {
  if (scale == 0.001) return "mm";
  if (scale == 0.01) return "cm";
  if (scale == 1.0) return "m";
  if (scale == 0.0254) return "inch";
  return "";
}

// Model-output lists of the POINT group: the parameter listing the labels, the prefix of its
// unit parameter, and the kind. POINT:TYPE_GROUPS may name more.
struct OutputList {
  std::string listName;
  std::string unitPrefix;
  PointKind kind;
};

PointKind kindOfList(const std::string& name) {
  const std::string n = toLower(name);
  if (n == "angles") return PointKind::Angle;
  if (n == "forces") return PointKind::Force;
  if (n == "moments") return PointKind::Moment;
  if (n == "powers") return PointKind::Power;
  if (n == "reactions") return PointKind::Reaction;
  return PointKind::Scalar;
}

std::vector<OutputList> outputLists(const Parameters& params) {
  std::vector<OutputList> lists = {
      {"ANGLES", "ANGLE", PointKind::Angle},    {"FORCES", "FORCE", PointKind::Force},
      {"MOMENTS", "MOMENT", PointKind::Moment}, {"POWERS", "POWER", PointKind::Power},
      {"SCALARS", "SCALAR", PointKind::Scalar}, {"REACTIONS", "REACTION", PointKind::Reaction}};
  // TYPE_GROUPS: pairs (list parameter, unit prefix), e.g. ("ANGLES", "ANGLE").
  const std::vector<std::string> typeGroups = params.strings("POINT", "TYPE_GROUPS");
  for (size_t i = 0; i + 1 < typeGroups.size(); i += 2) {
    const std::string& list = typeGroups[i];
    if (list.empty() || toLower(list) == "labels") continue;  // never the marker labels
    const bool known = std::any_of(lists.begin(), lists.end(), [&](const OutputList& l) {
      return toLower(l.listName) == toLower(list);
    });
    if (!known) lists.push_back({list, typeGroups[i + 1], kindOfList(list)});
  }
  return lists;
}

// "liu:LHEE" -> subject "liu", name "LHEE": by the file's declared prefixes, else at a colon.
void splitSubject(PointTrack& p, const std::vector<std::string>& prefixes,
                  const std::vector<std::string>& names) {
  for (size_t i = 0; i < prefixes.size(); ++i) {
    const std::string& prefix = prefixes[i];
    if (prefix.empty() || !startsWith(p.label, prefix) || p.label.size() == prefix.size()) continue;
    p.name = p.label.substr(prefix.size());
    p.subject = i < names.size() && !names[i].empty()
                    ? names[i]
                    : std::string(trimmed(prefix.substr(0, prefix.find_last_not_of(':') + 1)));
    return;
  }
  const size_t colon = p.label.find(':');
  if (colon != std::string::npos && colon > 0 && colon + 1 < p.label.size()) {
    p.subject = p.label.substr(0, colon);
    p.name = p.label.substr(colon + 1);
    return;
  }
  p.name = p.label;
}

void addUnique(std::vector<std::string>& list, const std::string& value) {
  if (!value.empty() && std::find(list.begin(), list.end(), value) == list.end())
    list.push_back(value);
}

// The frames a file declares, from the most specific source it has.
struct FrameCount {
  long long declared = 0;
  long long firstFrame = 1;
  std::vector<std::string> warnings;
};

FrameCount declaredFrames(const Header& h, const Parameters& params) {
  FrameCount out;
  out.firstFrame = h.firstFrame;
  const long long headerFrames =
      h.lastFrame >= h.firstFrame ? static_cast<long long>(h.lastFrame) - h.firstFrame + 1 : 0;
  long long pointFrames = 0;
  if (const auto* p = params.find("POINT", "FRAMES")) {
    const std::vector<double> v = params.numbers(*p, /*asUnsigned=*/true);
    if (!v.empty() && std::isfinite(v[0]) && v[0] >= 0 && v[0] < 4.3e9)
      pointFrames = static_cast<long long>(std::llround(v[0]));
  }
  long long longFrames = 0;
  if (const auto* p = params.find("POINT", "LONG_FRAMES")) {
    const std::vector<double> v = params.numbers(*p, true);
    if (p->type == 2 && v.size() >= 2) {
      longFrames = static_cast<long long>(v[0]) + (static_cast<long long>(v[1]) << 16);
    } else if (!v.empty() && std::isfinite(v[0]) && v[0] >= 0 && v[0] < 4.3e9) {
      longFrames = static_cast<long long>(std::llround(v[0]));
    }
  }
  // TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD: 32-bit frame numbers as two 16-bit words, the
  // low word first (Vicon's way past 65535 frames).
  long long trialFrames = 0;
  const auto* start = params.find("TRIAL", "ACTUAL_START_FIELD");
  const auto* end = params.find("TRIAL", "ACTUAL_END_FIELD");
  if (start && end && start->type == 2 && end->type == 2 && start->elements >= 2 &&
      end->elements >= 2) {
    const std::vector<double> s = params.numbers(*start, true);
    const std::vector<double> e = params.numbers(*end, true);
    const long long first = static_cast<long long>(s[0]) + (static_cast<long long>(s[1]) << 16);
    const long long last = static_cast<long long>(e[0]) + (static_cast<long long>(e[1]) << 16);
    if (last >= first) {
      trialFrames = last - first + 1;
      out.firstFrame = first;
    }
  }
  out.declared = pointFrames > 0 ? pointFrames : headerFrames;
  // Past 65535 frames the 16-bit counts wrap or saturate: the long forms win when larger.
  out.declared = std::max({out.declared, longFrames, trialFrames});
  if (pointFrames > 0 && headerFrames > 0 && pointFrames != headerFrames && out.declared < 65535) {
    out.warnings.push_back("the header's frames " + std::to_string(h.firstFrame) + ".." +
                           std::to_string(h.lastFrame) + " (" + std::to_string(headerFrames) +
                           ") disagree with POINT:FRAMES " + std::to_string(pointFrames) +
                           ": read " + std::to_string(out.declared));
  }
  return out;
}

// A marker set spans centimetres (a hand) to metres (a body, a lab's objects) per frame; read
// in the wrong unit by a factor of 1000 (a "m" truncated from "mm") it spans kilometres or
// millimetres.
constexpr double kMinPlausibleExtentM = 0.02;
constexpr double kMaxPlausibleExtentM = 50.0;
bool plausibleExtent(double m) {
  return m >= kMinPlausibleExtentM && m <= kMaxPlausibleExtentM;
}

}  // namespace

bool isC3dPath(const std::filesystem::path& path) {
  return toLower(path.extension().string()) == ".c3d";
}

C3dFile readC3dBytes(std::string_view data, const std::string& file,
                     const C3dReadOptions& options) {
  Bytes b(data, file);
  if (data.size() < kBlockBytes) {
    b.fail(0, "the file is " + std::to_string(data.size()) +
                  " bytes, too short for a C3D header (expected at least 512 bytes)");
  }
  if (!(options.unitScaleM >= 0.0 && options.unitScaleM <= kMaxUnitScaleM)) {
    throw ParseError(file, 0,
                     "unit scale override " + generalText(options.unitScaleM) +
                         ": expected a number of metres per unit in (0, " +
                         generalText(kMaxUnitScaleM) + "]");
  }
  // Byte 0: the parameter section's block; byte 1: 0x50, the C3D key.
  const size_t parameterBlock = b.u8(0, "the header");
  if (b.u8(1, "the header") != 0x50) {
    b.fail(1, "byte 1 is " + std::to_string(b.u8(1, "the header")) +
                  ", not 80 (0x50, the C3D key): expected a C3D file");
  }
  if (parameterBlock < 2) {
    b.fail(0, "the parameter section starts at block " + std::to_string(parameterBlock) +
                  " (expected block 2 or later: block 1 is the header)");
  }
  const size_t parameterStart = c3d::blockOffset(parameterBlock);
  b.need(parameterStart, 4, "the parameter section's header");
  // The processor type, in the parameter section's header, gives the byte order of every word,
  // the header's included.
  const int processorByte = *b.at(parameterStart + 3);
  if (processorByte < 84 || processorByte > 86) {
    b.fail(parameterStart + 3, "processor type " + std::to_string(processorByte) +
                                   " (expected 84 Intel, 85 DEC or 86 SGI/MIPS)");
  }
  b.setProcessor(static_cast<Processor>(processorByte));
  const Header h = readHeader(b);

  size_t parameterBlocks = *b.at(parameterStart + 2);
  MarkerTakeSource source;
  source.path = file;
  source.format = "c3d";
  if (parameterBlocks == 0) {
    parameterBlocks =
        h.dataStart > parameterBlock ? static_cast<size_t>(h.dataStart) - parameterBlock : 1;
    source.notes.push_back("the parameter section's header gives no block count: read " +
                           std::to_string(parameterBlocks) + " blocks, up to the data");
  }
  const Parameters params(b, parameterStart, parameterBlocks);
  for (const std::string& n : params.notes()) source.notes.push_back(n);
  for (const std::string& w : params.warnings()) source.warnings.push_back(w);

  C3dFileInfo info;
  info.processor = c3d::processorName(b.processor());
  info.parameterBlock = static_cast<int>(parameterBlock);
  for (const c3d::Group& g : params.groups()) info.groups.push_back(g.name);

  // --- Layout of a frame -------------------------------------------------------------------
  const c3d::Parameter* usedParam = params.find("POINT", "USED");
  const long long points = usedParam ? countOf(params.number("POINT", "USED", 0, true))
                                     : static_cast<long long>(h.points);
  if (usedParam && points != h.points) {
    source.warnings.push_back("POINT:USED says " + std::to_string(points) + " points, the header " +
                              std::to_string(h.points) + ": read POINT:USED");
  }
  const c3d::Parameter* scaleParam = params.find("POINT", "SCALE");
  const double scale = params.number("POINT", "SCALE", h.scale);
  if (!std::isfinite(scale) || std::abs(scale) > limits().valueMagnitude) {
    b.fail(scaleParam ? scaleParam->dataOffset : kScaleAt,
           "POINT:SCALE is " + number(scale) + " (expected a finite number)");
  }
  if ((scale < 0) != (h.scale < 0) && scaleParam) {
    source.warnings.push_back("POINT:SCALE (" + number(scale) + ") and the header's scale (" +
                              number(h.scale) + ") disagree on the storage: read POINT:SCALE");
  }
  const bool floats = scale < 0;
  info.storage = floats ? "float" : "int16";
  info.pointScale = scale;
  source.encoding = std::string(info.processor) + ", " + info.storage;
  if (!floats && scale == 0.0 && points > 0) {
    b.fail(kScaleAt, "POINT:SCALE is 0 with int16 storage (expected the size of one stored unit)");
  }
  const size_t wordBytes = floats ? 4 : 2;
  const long long dataStartParam =
      countOf(params.number("POINT", "DATA_START", 0, true), INT32_MAX);
  long long dataStart = dataStartParam > 0 ? dataStartParam : h.dataStart;
  if (dataStartParam > 0 && h.dataStart > 0 && dataStartParam != h.dataStart) {
    source.warnings.push_back("POINT:DATA_START (block " + std::to_string(dataStartParam) +
                              ") and the header (block " + std::to_string(h.dataStart) +
                              ") disagree: read POINT:DATA_START");
  } else if (dataStartParam == 0 && params.find("POINT", "DATA_START")) {
    source.notes.push_back("POINT:DATA_START is 0: the data starts at the header's block " +
                           std::to_string(h.dataStart));
  }
  if (dataStart <= static_cast<long long>(parameterBlock)) {
    b.fail(kDataStartAt, "the data starts at block " + std::to_string(dataStart) +
                             ", not after the parameter section (block " +
                             std::to_string(parameterBlock) + ")");
  }
  info.dataStartBlock = static_cast<int>(dataStart);
  const size_t dataOffset = c3d::blockOffset(static_cast<size_t>(dataStart));

  // Analog values per frame size every frame, whether or not they are read.
  const long long analogValues = h.analogValues;
  info.analogValuesPerFrame = static_cast<int>(analogValues);
  const double pointRate = params.number("POINT", "RATE", h.rate);

  if (points == 0) {
    const long long channels = countOf(params.number("ANALOG", "USED", 0, true));
    const double analogRate = params.number("ANALOG", "RATE", 0.0);
    std::string holds;
    if (analogValues > 0) {
      holds = ", only analog data: " + std::to_string(channels) + " channels";
      if (analogRate > 0.0) holds += " at " + number(analogRate) + " Hz";
    }
    throw ParseError(
        file, 0,
        "holds no 3D points (POINT:USED 0" + holds + "): a marker take needs marker trajectories");
  }
  if (points > limits().joints || points > INT32_MAX / 16) {
    b.fail(usedParam ? usedParam->dataOffset : kPointsAt,
           std::to_string(points) +
               " points per frame, more than a take may hold (its points count as joints) " +
               limitHint("joints"));
  }
  const size_t frameBytes =
      (static_cast<size_t>(points) * 4 + static_cast<size_t>(analogValues)) * wordBytes;

  FrameCount count = declaredFrames(h, params);
  for (const std::string& w : count.warnings) source.warnings.push_back(w);
  const long long held = dataOffset < data.size()
                             ? static_cast<long long>((data.size() - dataOffset) / frameBytes)
                             : 0;
  long long frames = count.declared;
  info.declaredFrames = static_cast<int>(std::min<long long>(count.declared, INT32_MAX));
  info.heldFrames = static_cast<int>(std::min<long long>(held, INT32_MAX));
  source.declaredFrames = info.declaredFrames;
  if (frames == 0) {
    frames = held;
    if (held > 0)
      source.warnings.push_back("the file declares no frame count: read the " +
                                std::to_string(held) + " frames its data holds");
  } else if (frames > held) {
    // The last block is padded to 512 bytes: frames of zero bytes after the data are padding,
    // not samples.
    long long kept = held;
    while (kept > 0) {
      const unsigned char* at = b.at(dataOffset + static_cast<size_t>(kept - 1) * frameBytes);
      if (std::any_of(at, at + frameBytes, [](unsigned char c) { return c != 0; })) break;
      --kept;
    }
    source.warnings.push_back(
        "the file declares " + std::to_string(count.declared) + " frames but its data holds " +
        std::to_string(held) + " (" +
        std::to_string(data.size() - std::min(data.size(), dataOffset)) + " bytes from block " +
        std::to_string(dataStart) + ", " + std::to_string(frameBytes) + " bytes per frame" +
        (kept < held ? ", the last " + std::to_string(held - kept) + " of them zero padding" : "") +
        "): read " + std::to_string(kept));
    frames = kept;
  }
  if (frames <= 0) {
    b.fail(std::min(dataOffset, data.size()),
           "the data section holds no complete frame (expected " + std::to_string(frameBytes) +
               " bytes per frame from block " + std::to_string(dataStart) + ")");
  }
  if (frames > limits().frames || frames > INT32_MAX) {
    b.fail(dataOffset,
           std::to_string(frames) + " frames are too many for one take " + limitHint("frames"));
  }
  detail::checkFrameTime(
      file, 0, 1.0 / pointRate,
      "at byte " +
          std::to_string(params.find("POINT", "RATE") ? params.find("POINT", "RATE")->dataOffset
                                                      : kRateAt) +
          ": a point rate of " + number(pointRate) + " Hz");
  if (count.firstFrame > INT32_MAX - frames) {
    b.fail(kFirstFrameAt, "the first frame is " + std::to_string(count.firstFrame) +
                              " (TRIAL:ACTUAL_START_FIELD or the header): expected a frame number "
                              "that leaves room for the take's " +
                              std::to_string(frames) + " frames below 2^31");
  }

  // --- Points: labels, kinds, units, subjects -----------------------------------------------
  const size_t n = static_cast<size_t>(points);
  std::vector<std::string> labels = params.continued("POINT", "LABELS", n);
  const std::vector<std::string> descriptions = params.continued("POINT", "DESCRIPTIONS", n);
  if (labels.size() < n) {
    source.warnings.push_back("POINT:LABELS names " + std::to_string(labels.size()) + " of " +
                              std::to_string(n) + " points: the others are named point_" +
                              std::to_string(labels.size() + 1) + " and on");
  }
  std::vector<std::string> prefixes = params.strings("SUBJECTS", "LABEL_PREFIXES");
  std::vector<std::string> subjectNames = params.strings("SUBJECTS", "NAMES");
  std::vector<PointTrack> tracks(n);
  int unnamed = 0;
  for (size_t i = 0; i < n; ++i) {
    PointTrack& p = tracks[i];
    p.label = i < labels.size() ? labels[i] : std::string();
    if (p.label.empty()) {
      p.label = "point_" + std::to_string(i + 1);
      if (i < labels.size()) ++unnamed;
    }
    if (i < descriptions.size()) p.description = descriptions[i];
    splitSubject(p, prefixes, subjectNames);
  }
  if (unnamed > 0) {
    source.warnings.push_back(std::to_string(unnamed) +
                              " points have an empty label: named point_N by their position");
  }
  // Model outputs by the POINT group's lists.
  for (const OutputList& list : outputLists(params)) {
    const std::vector<std::string> members = params.strings("POINT", list.listName);
    if (members.empty()) continue;
    std::set<std::string> names;
    for (const std::string& m : members) {
      if (!m.empty()) names.insert(toLower(m));
    }
    const std::vector<std::string> unit = params.strings("POINT", list.unitPrefix + "_UNITS");
    for (PointTrack& p : tracks) {
      if (p.kind != PointKind::Marker) continue;
      if (names.count(toLower(p.label)) || names.count(toLower(p.name))) {
        p.kind = list.kind;
        p.fileUnit = unit.empty() ? std::string() : unit.front();
      }
    }
  }
  // Units: one for all points, or one per point; missing or implausible ones are guessed below.
  const std::vector<std::string> units = params.strings("POINT", "UNITS");
  const bool perPoint = units.size() > 1;
  std::vector<double> scaleM(n, 0.0);
  std::set<std::string> unknownUnits;
  for (size_t i = 0; i < n; ++i) {
    PointTrack& p = tracks[i];
    if (p.kind != PointKind::Marker) continue;
    p.fileUnit = perPoint ? (i < units.size() ? units[i] : std::string())
                          : (units.empty() ? std::string() : units.front());
    scaleM[i] = unitScaleOf(p.fileUnit);
    if (scaleM[i] == 0.0 && !p.fileUnit.empty()) unknownUnits.insert(p.fileUnit);
  }
  source.unitsText = perPoint ? (units.empty() ? "" : units.front() + " (per point)")
                              : (units.empty() ? "" : units.front());

  // --- The data ------------------------------------------------------------------------------
  const int firstFrame = static_cast<int>(count.firstFrame);
  const double frameTimeS = 1.0 / pointRate;
  const double absScale = std::abs(scale);
  const c3d::Decoder d = b.decoder();
  // One sample in file units; the fourth word: negative marks a sample the system could not
  // measure, otherwise its low byte is the residual in units of |POINT:SCALE| (its high byte
  // the cameras that saw it).
  struct Sample {
    double x, y, z, r;
  };
  auto sampleAt = [&](long long f, size_t i) {
    const unsigned char* q =
        b.at(dataOffset + static_cast<size_t>(f) * frameBytes + i * 4 * wordBytes);
    if (floats) return Sample{d.f32(q), d.f32(q + 4), d.f32(q + 8), d.f32(q + 12)};
    return Sample{d.i16(q) * scale, d.i16(q + 2) * scale, d.i16(q + 4) * scale,
                  static_cast<double>(d.i16(q + 6))};
  };
  auto absent = [](const Sample& s) { return s.x == 0.0 && s.y == 0.0 && s.z == 0.0; };

  // Units to metres, decided before the take is filled: the declared unit, unless it puts the
  // marker set at a size no marker set has (a "m" truncated from "mm"); a missing one is mm,
  // the C3D custom, checked the same way.
  std::vector<size_t> markers;
  for (size_t i = 0; i < n; ++i) {
    if (tracks[i].kind == PointKind::Marker) markers.push_back(i);
  }
  auto medianExtent = [&](const std::vector<double>& metresPerUnit) {
    std::vector<double> extents;
    const long long step = std::max<long long>(1, frames / 200);
    for (long long f = 0; f < frames; f += step) {
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
      Eigen::Vector3d hi = -lo;
      int valid = 0;
      for (const size_t i : markers) {
        const Sample s = sampleAt(f, i);
        if (!(s.r >= 0.0) || absent(s) || !std::isfinite(s.x + s.y + s.z)) continue;
        const Eigen::Vector3d v = Eigen::Vector3d(s.x, s.y, s.z) * metresPerUnit[i];
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
        ++valid;
      }
      if (valid >= 3) extents.push_back((hi - lo).norm());
    }
    if (extents.empty()) return 0.0;
    std::nth_element(extents.begin(),
                     extents.begin() + static_cast<std::ptrdiff_t>(extents.size() / 2),
                     extents.end());
    return extents[extents.size() / 2];
  };
  std::vector<double> chosen(n, 1.0);
  if (options.unitScaleM > 0.0) {
    for (const size_t i : markers) chosen[i] = options.unitScaleM;
    source.unitsChoice = "override";
  } else {
    bool missing = false;
    for (const size_t i : markers) {
      chosen[i] = scaleM[i];
      if (chosen[i] == 0.0) {
        chosen[i] = 0.001;
        missing = true;
      }
    }
    source.unitsChoice = missing ? "guessed" : "declared";
    const double extent = medianExtent(chosen);
    const std::string was = source.unitsText.empty()
                                ? std::string("no POINT:UNITS")
                                : "POINT:UNITS " + quoteToken(source.unitsText);
    if (extent > 0.0 && !plausibleExtent(extent)) {
      double best = 0.0, bestDistance = std::numeric_limits<double>::infinity();
      for (const double candidate : {0.001, 0.01, 1.0, 0.0254}) {
        const double e = medianExtent(std::vector<double>(n, candidate));
        const double distance = std::abs(std::log(e));  // from a marker set of 1 m
        if (plausibleExtent(e) && distance < bestDistance) {
          best = candidate;
          bestDistance = distance;
        }
      }
      if (best > 0.0) {
        for (const size_t i : markers) chosen[i] = best;
        source.unitsChoice = "guessed";
        source.warnings.push_back(was + (missing ? " (mm assumed)" : "") +
                                  " makes the markers span " + number(extent) +
                                  " m per frame, no marker set's size: read as " +
                                  unitNameOf(best) + " (check it, or give --unit-scale)");
      } else {
        source.warnings.push_back(was + " makes the markers span " + number(extent) +
                                  " m per frame, and no unit gives a marker set's size: kept");
      }
    } else if (missing) {
      source.warnings.push_back(
          (unknownUnits.empty() ? was
                                : "unknown POINT:UNITS " + quoteToken(*unknownUnits.begin())) +
          ": read as mm, the C3D custom" +
          (extent > 0.0 ? " (the markers then span " + number(extent) + " m per frame)" : ""));
    }
  }
  source.unitScaleM = markers.empty() ? 1.0 : chosen[markers.front()];
  for (const size_t i : markers) tracks[i].unitScale = chosen[i];

  if (markerTakeBytes(static_cast<double>(frames), static_cast<double>(points)) >
      static_cast<double>(limits().motionBytes)) {
    b.fail(dataOffset, std::to_string(frames) + " frames of " + std::to_string(points) +
                           " points are too large for one take " + limitHint("motion_bytes"));
  }
  MarkerTake take(std::move(tracks), frameTimeS, static_cast<int>(frames), firstFrame);
  std::vector<unsigned char> isMarker(n, 0);
  for (const size_t i : markers) isMarker[i] = 1;
  const double magnitude = limits().valueMagnitude;
  long long absentAtOrigin = 0;
  for (long long f = 0; f < frames; ++f) {
    for (size_t i = 0; i < n; ++i) {
      const Sample s = sampleAt(f, i);
      bool valid = s.r >= 0.0;
      float residual = std::numeric_limits<float>::quiet_NaN();
      if (valid) {
        if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) ||
            std::abs(s.x) > magnitude || std::abs(s.y) > magnitude || std::abs(s.z) > magnitude) {
          b.fail(dataOffset + static_cast<size_t>(f) * frameBytes + i * 4 * wordBytes,
                 "point " + quoteToken(take.point(static_cast<int>(i)).label) + " at frame " +
                     std::to_string(firstFrame + f) + " is (" + number(s.x) + ", " + number(s.y) +
                     ", " + number(s.z) +
                     "), valid by its residual (expected finite coordinates within " +
                     number(magnitude) + ", or a negative residual marking the sample invalid)");
        }
        const double word = std::isfinite(s.r) && s.r < 65536.0 ? std::floor(s.r) : 0.0;
        residual = static_cast<float>(std::fmod(word, 256.0) * absScale * chosen[i]);
        if (isMarker[i] && absent(s)) {
          // Some writers leave an absent marker at the origin with a valid residual.
          valid = false;
          ++absentAtOrigin;
        }
      }
      take.setSample(static_cast<int>(f), static_cast<int>(i),
                     Eigen::Vector3d(s.x, s.y, s.z) * chosen[i], valid, residual);
    }
  }
  if (absentAtOrigin > 0) {
    source.notes.push_back(std::to_string(absentAtOrigin) +
                           " marker samples at exactly (0, 0, 0) with a valid residual read as "
                           "absent (a writer's way of leaving out a marker)");
  }

  // --- Subjects, manufacturer ------------------------------------------------------------------
  const long long subjectsUsed =
      countOf(params.number("SUBJECTS", "USED", static_cast<double>(subjectNames.size())));
  for (size_t i = 0; i < subjectNames.size() && static_cast<long long>(i) < subjectsUsed; ++i)
    addUnique(take.subjects, subjectNames[i]);
  for (const PointTrack& p : take.points()) addUnique(take.subjects, p.subject);
  for (const std::string& s : params.strings("SUBJECT", "NAME")) addUnique(take.subjects, s);
  {
    std::string who;
    for (const char* key : {"COMPANY", "SOFTWARE", "VERSION_LABEL"}) {
      const std::vector<std::string> v = params.strings("MANUFACTURER", key);
      if (!v.empty() && !v.front().empty()) who += (who.empty() ? "" : ", ") + v.front();
    }
    source.manufacturer = who;
  }

  // --- Events ------------------------------------------------------------------------------
  // The file's clock: an event at t seconds falls on frame round(t x rate) + 1 of the file's
  // frame numbers (time 0 is frame 1, whatever the first stored frame): checked on the shared
  // gait files, whose Foot Strike events fall on the heel's lowest point.
  auto frameOf = [&](double t) {
    const double f = std::round(t * pointRate) + 1.0;
    return f > INT32_MIN && f < INT32_MAX ? static_cast<int>(f) : 0;
  };
  if (const auto* timesParam = params.find("EVENT", "TIMES")) {
    const std::vector<double> times = params.numbers(*timesParam);
    const bool pairs = timesParam->dims.size() >= 2 && timesParam->dims[0] == 2;
    const size_t available = pairs ? times.size() / 2 : times.size();
    const double usedValue = params.number("EVENT", "USED", static_cast<double>(available), true);
    const size_t used = static_cast<size_t>(countOf(usedValue));
    if (used > available) {
      source.warnings.push_back("EVENT:USED says " + std::to_string(used) +
                                " events, EVENT:TIMES holds " + std::to_string(available) +
                                ": read " + std::to_string(available));
    }
    const size_t events = std::min(used, available);
    const std::vector<std::string> evLabels = params.strings("EVENT", "LABELS");
    const std::vector<std::string> contexts = params.strings("EVENT", "CONTEXTS");
    const std::vector<std::string> evSubjects = params.strings("EVENT", "SUBJECTS");
    const std::vector<std::string> evDescriptions = params.strings("EVENT", "DESCRIPTIONS");
    for (size_t i = 0; i < events; ++i) {
      TakeEvent e;
      e.timeS = pairs ? 60.0 * times[2 * i] + times[2 * i + 1] : times[i];
      if (!std::isfinite(e.timeS) || std::abs(e.timeS) > 1e9) {
        source.warnings.push_back("event " + std::to_string(i + 1) + " has time " +
                                  number(e.timeS) + " s: left out");
        continue;
      }
      e.label = i < evLabels.size() ? evLabels[i] : std::string();
      e.context = i < contexts.size() ? contexts[i] : std::string();
      e.subject = i < evSubjects.size() ? evSubjects[i] : std::string();
      e.description = i < evDescriptions.size() ? evDescriptions[i] : std::string();
      e.fileFrame = frameOf(e.timeS);
      classifyEvent(e);
      take.events.push_back(std::move(e));
    }
  }
  // The header's events (up to 18, with 4-character labels when word 150 is 12345).
  const int headerEventCount = b.u16(kEventCountAt, "the header");
  if (headerEventCount > 0 && headerEventCount <= kMaxHeaderEvents) {
    const bool haveLabels = b.u16(kEventKeyAt, "the header") == 12345;
    for (int i = 0; i < headerEventCount; ++i) {
      TakeEvent e;
      e.fromHeader = true;
      e.timeS = b.f32(kEventTimesAt + 4 * static_cast<size_t>(i), "the header's events");
      if (!std::isfinite(e.timeS) || std::abs(e.timeS) > 1e9) continue;
      if (haveLabels) {
        e.label =
            c3d::trimField(b.text(kEventLabelsAt + 4 * static_cast<size_t>(i), 4, "the header"));
      }
      const bool shown = b.u8(kEventFlagsAt + static_cast<size_t>(i), "the header") != 0;
      e.description = shown ? "header event" : "header event (display off)";
      e.fileFrame = frameOf(e.timeS);
      classifyEvent(e);
      take.events.push_back(std::move(e));
      ++info.headerEvents;
    }
  }
  std::stable_sort(take.events.begin(), take.events.end(),
                   [](const TakeEvent& a, const TakeEvent& b2) { return a.timeS < b2.timeS; });

  // --- Analog ------------------------------------------------------------------------------
  if (analogValues > 0) {
    AnalogSummary& analog = take.analog;
    long long channels = countOf(params.number("ANALOG", "USED", 0, true));
    if (channels == 0 && h.analogPerFrame > 0 && analogValues % h.analogPerFrame == 0)
      channels = analogValues / h.analogPerFrame;
    if (channels <= 0 || analogValues % channels != 0) {
      source.warnings.push_back(
          std::to_string(analogValues) + " analog values per frame do not split into " +
          std::to_string(channels) + " channels (ANALOG:USED): the analog data is skipped");
    } else {
      const size_t c = static_cast<size_t>(channels);
      analog.samplesPerFrame = static_cast<int>(analogValues / channels);
      analog.rateHz = params.number("ANALOG", "RATE", pointRate * analog.samplesPerFrame);
      const std::vector<std::string> aLabels = params.continued("ANALOG", "LABELS", c);
      const std::vector<std::string> aUnits = params.continued("ANALOG", "UNITS", c);
      const std::vector<std::string> aDescriptions = params.continued("ANALOG", "DESCRIPTIONS", c);
      const std::vector<double> aScale = params.continuedNumbers("ANALOG", "SCALE", c);
      const std::vector<double> aOffset = params.continuedNumbers("ANALOG", "OFFSET", c);
      const double genScale = params.number("ANALOG", "GEN_SCALE", 1.0);
      const std::vector<std::string> format = params.strings("ANALOG", "FORMAT");
      const bool unsignedInts = !format.empty() && toLower(format.front()) == "unsigned";
      analog.channels.resize(c);
      for (size_t i = 0; i < c; ++i) {
        AnalogChannel& ch = analog.channels[i];
        ch.label = i < aLabels.size() && !aLabels[i].empty() ? aLabels[i]
                                                             : "channel_" + std::to_string(i + 1);
        ch.unit = i < aUnits.size() ? aUnits[i] : std::string();
        ch.description = i < aDescriptions.size() ? aDescriptions[i] : std::string();
        ch.scale = i < aScale.size() ? aScale[i] : 1.0;
        ch.offset = i < aOffset.size() ? aOffset[i] : 0.0;
        // OFFSET is int16; with unsigned samples it is read as unsigned too.
        if (unsignedInts && ch.offset < 0) ch.offset += 65536.0;
        ch.genScale = genScale;
        ch.minValue = ch.maxValue = std::numeric_limits<double>::quiet_NaN();
      }
      const double samples = static_cast<double>(frames) * analog.samplesPerFrame;
      if (options.readAnalog) {
        if (samples * static_cast<double>(c) * sizeof(float) >
            static_cast<double>(limits().motionBytes)) {
          b.fail(dataOffset, std::to_string(frames) + " frames of " + std::to_string(c) +
                                 " analog channels at " + std::to_string(analog.samplesPerFrame) +
                                 " samples per frame are too large " + limitHint("motion_bytes"));
        }
        analog.samples.assign(c, std::vector<float>(static_cast<size_t>(samples)));
        std::vector<double> lo(c, std::numeric_limits<double>::infinity()), hi(c, -lo[0]);
        const size_t pointBytes = n * 4 * wordBytes;
        const size_t spf = static_cast<size_t>(analog.samplesPerFrame);
        for (long long f = 0; f < frames; ++f) {
          const unsigned char* q =
              b.at(dataOffset + static_cast<size_t>(f) * frameBytes + pointBytes);
          for (size_t s = 0; s < spf; ++s) {
            for (size_t i = 0; i < c; ++i, q += wordBytes) {
              const double raw = floats         ? static_cast<double>(d.f32(q))
                                 : unsignedInts ? static_cast<double>(d.u16(q))
                                                : static_cast<double>(d.i16(q));
              const AnalogChannel& ch = analog.channels[i];
              const double v = (raw - ch.offset) * ch.scale * ch.genScale;
              analog.samples[i][static_cast<size_t>(f) * spf + s] = static_cast<float>(v);
              if (v < lo[i]) lo[i] = v;
              if (v > hi[i]) hi[i] = v;
            }
          }
        }
        for (size_t i = 0; i < c; ++i) {
          analog.channels[i].minValue = lo[i];
          analog.channels[i].maxValue = hi[i];
        }
        analog.read = true;
      }
    }
  }
  take.source = std::move(source);
  return C3dFile{std::move(take), std::move(info)};
}

C3dFile readC3dFile(const std::filesystem::path& path, const C3dReadOptions& options) {
  const std::string bytes = readFileText(path);
  return readC3dBytes(bytes, path.string(), options);
}

MarkerTake readC3d(const std::filesystem::path& path, const C3dReadOptions& options) {
  return readC3dFile(path, options).take;
}

}  // namespace stepgraph::io
