// stepgraph inspect FILE... [--json] [--frame N]... [--unit-scale M] [--frame-time S] [--up AXIS]
//                  [--skip-frames N] [--skeleton F.asf] [--contacts] [--events] [--gait]
//                  [--config C] [--no-resample]
// What a motion file holds and how stepgraph reads it: format, frames and timing, the unit guess,
// the skeleton, root speed, load warnings (synthetic T-pose, teleports; those in frames skipped
// with --skip-frames as handled) and, on request, world joint positions at given file frames
// and the foot contacts and steps the analysis detects, in file frames (--contacts: what an
// annotation's frames count, docs/annotations.md), a marker take's lab events against the
// detector (--events) and the take's gait parameters (--gait). A C3D file (lab markers) gets
// its own report (InspectC3d.h); the three analysis views work on it as on a skeleton take.
// Every file is reported even when others fail.
// Exit codes: 0 when every file loaded (and every requested frame exists), 1 when any file
// failed, 2 for usage errors (a --frame a file does not have: that file is reported by the
// error alone, the others in full).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "Commands.h"
#include "InspectC3d.h"
#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/GaitNorms.h"
#include "stepgraph/analytics/GaitSummary.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/io/Memory.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/pipeline/Dataset.h"
#include "stepgraph/pipeline/TakeContacts.h"

namespace stepgraph::cli {

namespace {

using Json = nlohmann::ordered_json;

struct InspectArgs {
  std::vector<std::string> files;
  bool json = false;
  std::vector<int> frames;
  double unitScaleM = 0.0;
  double frameTimeS = 0.0;
  std::optional<UpDirection> up;  ///< --up; absent: detected
  int skipFrames = 0;
  bool skipFramesGiven = false;
  std::string skeleton;
  bool contacts = false;
  bool events = false;  ///< --events: the lab's gait events against the detector's
  bool gait = false;    ///< --gait: the take's gait parameters
  AnalysisFlags flags;  ///< --config and --no-resample, for --contacts
  std::string manifest;
  AnalysisOptions analysis;  ///< what the flags give
};

const char* anomalyKind(Anomaly::Kind kind) {
  return kind == Anomaly::Kind::TPoseFrame ? "tpose" : "root_teleport";
}

// Forward kinematics for what the report shows, not for every joint of every frame (once 21 %
// of `inspect`): the same products as computeAllPositions (rotation matrices, parent first), so
// the numbers are the same to the bit.
class Kinematics {
 public:
  explicit Kinematics(const Motion& motion) : motion_(motion) {}
  /// World positions of every joint at one frame.
  std::vector<Eigen::Vector3d> frame(int f) const {
    const int n = motion_.jointCount();
    std::vector<Eigen::Vector3d> p(static_cast<size_t>(n));
    std::vector<Eigen::Matrix3d> world(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<size_t>(j);
      const int parent = motion_.skeleton().joint(j).parent;
      const Eigen::Matrix3d local = motion_.localRotation(f, j).toRotationMatrix();
      const Eigen::Vector3d& t = motion_.localTranslationM(f, j);
      if (parent < 0) {
        p[uj] = t;
        world[uj] = local;
      } else {
        const auto up = static_cast<size_t>(parent);
        p[uj] = p[up] + world[up] * t;
        world[uj] = world[up] * local;
      }
    }
    return p;
  }
  /// World positions of one joint over every frame: its chain to the root only.
  std::vector<Eigen::Vector3d> track(int joint) const {
    std::vector<int> chain;
    for (int j = joint; j >= 0; j = motion_.skeleton().joint(j).parent) chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    std::vector<Eigen::Vector3d> out(static_cast<size_t>(motion_.frameCount()));
    for (int f = 0; f < motion_.frameCount(); ++f) {
      Eigen::Vector3d p = motion_.localTranslationM(f, chain[0]);
      Eigen::Matrix3d world = motion_.localRotation(f, chain[0]).toRotationMatrix();
      for (size_t k = 1; k < chain.size(); ++k) {
        p = p + world * motion_.localTranslationM(f, chain[k]);
        world = world * motion_.localRotation(f, chain[k]).toRotationMatrix();
      }
      out[static_cast<size_t>(f)] = p;
    }
    return out;
  }

 private:
  const Motion& motion_;
};

// The joint that carries the capture's trajectory, with its track: the root, unless the root
// stays put and a child with position channels moves instead (Bandai Namco's joint_Root / Hips).
std::pair<int, std::vector<Eigen::Vector3d>> trajectoryJoint(const Motion& motion,
                                                             const Kinematics& fk) {
  auto travel = [&](const std::vector<Eigen::Vector3d>& track) {
    double sum = 0.0;
    for (size_t f = 1; f < track.size(); ++f) sum += (track[f] - track[f - 1]).norm();
    return sum;
  };
  std::vector<Eigen::Vector3d> root = fk.track(0);
  if (travel(root) > 1e-9 || motion.frameCount() < 2) return {0, std::move(root)};
  for (int j : motion.skeleton().children(0)) {
    const auto& channels = motion.skeleton().joint(j).channels;
    const bool positionsChannels =
        std::any_of(channels.begin(), channels.end(), [](Channel c) { return !isRotation(c); });
    if (!positionsChannels) continue;
    std::vector<Eigen::Vector3d> child = fk.track(j);
    if (travel(child) > 1e-9) return {j, std::move(child)};
  }
  return {0, std::move(root)};
}

struct Speed {
  double meanMps = 0.0;
  double maxMps = 0.0;
  int joint = 0;
  int firstFrame = 0;  ///< first motion frame measured (leading anomalies left out)
};

// Horizontal speed (the up axis removed) by central differences over +-50 ms, which keeps
// marker jitter at 120 Hz from dominating the maximum. Leading anomaly frames still in the
// motion (a synthetic T-pose, the jump out of it: what --skip-frames would drop) are left out:
// their jump is no speed of the capture (Perception Neuron's T-pose frame gave "max 11 m/s").
Speed rootSpeed(const Motion& motion, const Kinematics& fk) {
  Speed speed;
  const int frames = motion.frameCount();
  if (frames < 2 || motion.jointCount() == 0) return speed;
  const auto [joint, track] = trajectoryJoint(motion, fk);
  speed.joint = joint;
  const MotionSource& source = motion.source();
  const int first =
      std::clamp(suggestedSkipFrames(source.anomalies) - source.fileFrameOffset, 0, frames - 2);
  speed.firstFrame = first;
  const int up = static_cast<int>(motion.upAxis());
  const int k = std::max(1, static_cast<int>(std::lround(0.05 / motion.frameTimeS())));
  double sum = 0.0;
  for (int f = first; f < frames; ++f) {
    const int a = std::max(first, f - k);
    const int b = std::min(frames - 1, f + k);
    Eigen::Vector3d d = track[static_cast<size_t>(b)] - track[static_cast<size_t>(a)];
    d[up] = 0.0;
    const double v = d.norm() / ((b - a) * motion.frameTimeS());
    sum += v;
    speed.maxMps = std::max(speed.maxMps, v);
  }
  speed.meanMps = sum / (frames - first);
  return speed;
}

// Standing height: the taller of the rest pose and the first frame (some rigs' rest poses do
// not stand, e.g. Bandai Namco's).
double standingHeightM(const Motion& motion, const Kinematics& fk) {
  double height = restHeightM(motion);
  if (motion.frameCount() > 0) {
    const std::vector<Eigen::Vector3d> positions = fk.frame(0);
    const int up = static_cast<int>(motion.upAxis());
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (int j = 0; j < motion.jointCount(); ++j) {
      lo = std::min(lo, positions[static_cast<size_t>(j)][up]);
      hi = std::max(hi, positions[static_cast<size_t>(j)][up]);
    }
    height = std::max(height, hi - lo);
  }
  return height;
}

std::vector<std::string> channelNames(const Joint& joint) {
  std::vector<std::string> names;
  for (Channel c : joint.channels) names.emplace_back(channelName(c));
  return names;
}

struct FileReport {
  Json json;
  bool ok = true;
  bool usageError = false;  ///< a --frame the file does not have: exit 2, no report
  std::vector<std::string> errors;
};

// The contacts and steps as `stepgraph analyze` detects them and the studio shows them
// (pipeline/TakeContacts.h), in file frames. With --manifest, the file's row gives its load
// options (frame time, skipped frames, unit, frame range) and its take id, so that the contacts
// are exactly the analysis'.
pipeline::TakeContacts analysedTake(const std::string& file, const InspectArgs& args,
                                    TakeSource& source) {
  source = pipeline::fileTakeSource(file, args.analysis);
  if (!args.manifest.empty()) {
    const std::optional<TakeSource> row = pipeline::findDatasetTake(args.manifest, file);
    if (!row) throw std::runtime_error("not a take of " + args.manifest + " (no row names it)");
    source = *row;
  }
  if (args.frameTimeS > 0.0) source.frameTimeS = args.frameTimeS;
  if (args.unitScaleM > 0.0) source.unitScaleM = args.unitScaleM;
  if (args.up) source.up = args.up;
  if (args.skipFramesGiven) source.skipFrames = args.skipFrames;
  pipeline::TakeContacts take = pipeline::takeContacts(source, args.analysis);
  if (take.analysis.failed) throw std::runtime_error(take.analysis.error);
  return take;
}

Json contactsOf(const pipeline::TakeContacts& take, const TakeSource& source,
                const InspectArgs& args) {
  const Motion& prepared = take.prepared;
  const SourceFrames& frames = take.analysis.sourceFrames;
  const TakeSteps& steps = take.analysis.steps;
  Json out;
  if (!args.manifest.empty()) out["take"] = source.id;
  out["analysis_fps"] = 1.0 / prepared.frameTimeS();
  out["first_file_frame"] = frames.firstFileFrame;
  out["last_file_frame"] = frames.lastFileFrame();
  // A marker take counts its stored frames from 0, as annotations do; the C3D numbers them
  // from its first frame.
  if (const auto& m = take.input.motion.source().markers) out["c3d_first_frame"] = m->c3dFirstFrame;
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    Json list = Json::array();
    for (const ContactInterval& c : steps.contacts.intervals(foot)) {
      int first = 0, last = 0;
      frames.toFileRange(c.first, c.last, first, last);
      list.push_back({{"on_frame", first},
                      {"off_frame", last},
                      {"start_s", c.first * prepared.frameTimeS()},
                      {"end_s", c.last * prepared.frameTimeS()}});
    }
    out[footName(foot)] = std::move(list);
  }
  Json list = Json::array();
  for (const Step& s : steps.steps) {
    list.push_back({{"index", s.index},
                    {"foot", footName(s.foot)},
                    {"start_frame", frames.toFile(s.startFrame)},
                    {"end_frame", frames.toFile(s.endFrame)},
                    {"speed_mps", s.speedMps},
                    {"class", actionClassName(s.actionClass)},
                    {"rest", s.fromRest ? "from"
                             : s.toRest ? "to"
                                        : ""}});
  }
  out["steps"] = std::move(list);
  out["warnings"] = steps.warnings;
  return out;
}

Json finiteOr(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json eventSummaryJson(const EventOffsetSummary& s) {
  return {{"events", s.events},
          {"matched", s.matched},
          {"median_abs_ms", s.medianAbsMs},
          {"max_abs_ms", s.maxAbsMs},
          {"median_ms", s.medianMs},
          {"median_abs_frames", s.medianAbsFrames},
          {"max_abs_frames", s.maxAbsFrames}};
}

// --events: the lab's gait events against the detector's (analytics/LabEvents.h).
Json eventsOf(const pipeline::TakeContacts& take) {
  const TakeAnalysis& t = take.analysis;
  if (!t.markerTake) {
    throw std::runtime_error(
        "a skeleton take holds no lab events (--events reads the gait "
        "events of a marker take, .c3d)");
  }
  const EventComparison& c = t.labEvents;
  Json out;
  out["analysis_fps"] = 1.0 / take.prepared.frameTimeS();
  out["file_fps"] = c.fileFrameTimeS > 0.0 ? 1.0 / c.fileFrameTimeS : 0.0;
  out["match_window_s"] = kEventMatchS;
  Json list = Json::array();
  for (const EventOffset& e : c.events) {
    list.push_back({{"label", e.label},
                    {"foot", footName(e.foot)},
                    {"kind", gaitEventKindName(e.kind)},
                    {"file_frame", e.fileFrame},
                    {"event_s", e.eventS},
                    {"in_take", e.inTake},
                    {"matched", e.matched},
                    {"detected_s", e.matched ? Json(e.detectedS) : Json(nullptr)},
                    {"offset_ms", e.matched ? Json(e.offsetMs) : Json(nullptr)},
                    {"offset_frames", e.matched ? Json(e.offsetFrames) : Json(nullptr)}});
  }
  out["events"] = std::move(list);
  out["strikes"] = eventSummaryJson(c.strikes);
  out["foot_offs"] = eventSummaryJson(c.offs);
  out["all"] = eventSummaryJson(c.all);
  return out;
}

// --gait: the take's gait parameters (analytics/Gait.h), per step and summarised.
Json gaitOf(const pipeline::TakeContacts& take) {
  const TakeGait& g = take.analysis.gait;
  const SourceFrames& frames = take.analysis.sourceFrames;
  Json out;
  out["analysis_fps"] = 1.0 / take.prepared.frameTimeS();
  out["leg_length_m"] = g.legLengthM;
  Json steps = Json::array();
  for (const GaitStep& s : g.steps) {
    Json j = {{"index", s.index},
              {"start_frame", frames.toFile(s.startFrame)},
              {"end_frame", frames.toFile(s.endFrame)},
              {"foot", footName(s.leadingFoot)},
              {"partial", gaitPartialText(s.partial)}};
    for (const GaitMeasureInfo& m : gaitMeasures()) j[m.key] = finiteOr(gaitValue(s, m.measure));
    steps.push_back(std::move(j));
  }
  out["steps"] = std::move(steps);
  const GaitSummary summary = summarizeGait(g);
  Json stats = Json::object();
  for (const GaitMeasureInfo& m : gaitMeasures()) {
    const GaitStat& st = summary.stat(m.measure);
    stats[m.key] = {{"count", st.count},
                    {"mean", finiteOr(st.mean)},
                    {"sd", finiteOr(st.sd)},
                    {"cv_pct", finiteOr(st.cvPct)}};
  }
  out["complete_steps"] = summary.completeSteps;
  out["summary"] = std::move(stats);
  out["symmetry_pct"] = {{"step_length", finiteOr(summary.stepLength.indexPct)},
                         {"step_time", finiteOr(summary.stepTime.indexPct)},
                         {"stance", finiteOr(summary.stance.indexPct)}};
  out["froude"] = finiteOr(summary.froude);
  // The norms of the take's action (its labels, else the class of most of its steps).
  std::string action;
  for (const std::string& l : take.analysis.labels) action += (action.empty() ? "" : ">") + l;
  out["action"] = action;
  Json flags = Json::array();
  if (const std::optional<GaitRegime> regime = gaitRegimeOf(action)) {
    out["norms"] = gaitRegimeName(*regime);
    out["context"] = gaitContextText(summary, *regime);
    for (const GaitFlag& f : checkGaitNorms(summary, *regime)) flags.push_back(gaitFlagText(f));
  } else {
    out["norms"] = nullptr;
  }
  out["flags"] = std::move(flags);
  return out;
}

// --contacts, --events, --gait: one analysis of the take, each view from it.
void analysisViews(const std::string& file, const InspectArgs& args, Json& out,
                   std::vector<std::string>& errors) {
  if (!args.contacts && !args.events && !args.gait) return;
  TakeSource source;
  std::optional<pipeline::TakeContacts> take;
  try {
    take = analysedTake(file, args, source);
  } catch (const std::exception& e) {
    errors.push_back(file + ": analysis: " + e.what());
    return;
  }
  auto view = [&](bool wanted, const char* key, auto&& make) {
    if (!wanted) return;
    try {
      out[key] = make();
    } catch (const std::exception& e) {
      errors.push_back(file + ": " + key + ": " + e.what());
    }
  };
  view(args.contacts, "contacts", [&] { return contactsOf(*take, source, args); });
  view(args.events, "lab_events", [&] { return eventsOf(*take); });
  view(args.gait, "gait", [&] { return gaitOf(*take); });
}
void describeFile(const std::string& file, const InspectArgs& args, const io::LoadOptions& options,
                  FileReport& report);

FileReport inspectFile(const std::string& file, const InspectArgs& args) {
  FileReport report;
  Json& out = report.json;
  out["file"] = file;
  io::LoadOptions options;
  options.unitScaleM = args.unitScaleM;
  options.up = args.up;
  options.frameTimeS = args.frameTimeS;
  options.skipFrames = args.skipFrames;
  options.skeletonPath = args.skeleton;
  try {
    describeFile(file, args, options, report);
  } catch (const std::exception& e) {
    // One bad file never loses the rest of the batch, whatever failed (loading, or computing
    // on a motion the loader accepted).
    report = FileReport{};
    report.json["file"] = file;
    report.ok = false;
    report.errors.push_back(e.what());
    report.json["ok"] = false;
    report.json["error"] = e.what();
  }
  return report;
}

// The --frame values the file does not have: a usage error each (the command line asks for
// something the file cannot give), named with the frames it does have.
std::vector<std::string> missingFrames(const std::string& file, const InspectArgs& args,
                                       const MotionSource& source) {
  std::vector<std::string> errors;
  const int last = source.fileFrameCount - 1;
  for (int fileFrame : args.frames) {
    if (fileFrame > last) {
      errors.push_back("--frame " + std::to_string(fileFrame) + ": " + file +
                       " has file frames 0.." + std::to_string(last) + " (" +
                       std::to_string(source.fileFrameCount) +
                       " frames): expected a frame in that range");
    } else if (fileFrame < source.fileFrameOffset) {
      errors.push_back("--frame " + std::to_string(fileFrame) + ": " + file + " frames before " +
                       std::to_string(source.fileFrameOffset) + " are skipped (--skip-frames " +
                       std::to_string(args.skipFrames) + "): expected a frame from " +
                       std::to_string(source.fileFrameOffset) + " to " + std::to_string(last));
    }
  }
  return errors;
}

void describeFile(const std::string& file, const InspectArgs& args, const io::LoadOptions& options,
                  FileReport& report) {
  Json& out = report.json;
  if (io::isC3dPath(file)) {
    // A lab capture: markers, not a skeleton (InspectC3d.h).
    describeC3d(file, {args.unitScaleM, args.frames}, out, report.errors);
    analysisViews(file, args, out, report.errors);
    if (!report.errors.empty()) {
      report.ok = false;
      out["ok"] = false;
      std::string all;
      for (const auto& e : report.errors) all += (all.empty() ? "" : "; ") + e;
      out["error"] = all;
    }
    return;
  }
  const Motion motion = io::loadMotion(file, options);
  const MotionSource& source = motion.source();
  // Positions of every frame, and for --contacts the analysis' working set: within the run's
  // memory (a 27 MB file of 10,000 joints within every other limit once took 1 GB).
  const double jointFrames = static_cast<double>(motion.frameCount()) * motion.jointCount();
  io::checkMemory(static_cast<std::uint64_t>(
                      jointFrames * (sizeof(Eigen::Vector3d) + (args.contacts ? 2.0 * 80.0 : 0.0))),
                  "inspecting " + file);
  if (std::vector<std::string> missing = missingFrames(file, args, source); !missing.empty()) {
    report.ok = false;
    report.usageError = true;
    std::string all;
    for (const auto& e : missing) all += (all.empty() ? "" : "; ") + e;
    out["ok"] = false;
    out["error"] = all;
    report.errors = std::move(missing);
    return;
  }
  const Kinematics fk(motion);
  const Speed speed = rootSpeed(motion, fk);
  const int n = motion.jointCount();

  out["ok"] = true;
  out["format"] = source.format;
  out["frames"] = motion.frameCount();
  out["file_frames"] = source.fileFrameCount;
  out["first_file_frame"] = source.fileFrameOffset;
  out["frame_time_s"] = motion.frameTimeS();
  out["duration_s"] = motion.durationS();
  out["unit_scale_m"] = source.unitScaleM;
  out["units_guess"] = source.unitsGuess;
  // The file's up axis (the motion itself is turned +Y up), and how it was chosen.
  out["up_axis"] = upDirectionName(source.fileUp);
  out["up_choice"] = source.upChoice;
  out["height_m"] = standingHeightM(motion, fk);
  Json joints = Json::array();
  for (const Joint& joint : motion.skeleton().joints()) {
    Json j;
    j["name"] = joint.name;
    j["parent"] =
        joint.parent < 0 ? Json(nullptr) : Json(motion.skeleton().joint(joint.parent).name);
    j["channels"] = channelNames(joint);
    j["end_site"] = joint.isEndSite;
    joints.push_back(std::move(j));
  }
  out["joints"] = std::move(joints);
  out["root_speed_mps"] = {{"mean", speed.meanMps},
                           {"max", speed.maxMps},
                           {"joint", motion.skeleton().joint(speed.joint).name},
                           {"from_file_frame", source.fileFrameOffset + speed.firstFrame}};
  out["warnings"] = source.warnings;
  out["notes"] = source.notes;
  Json anomalies = Json::array();
  for (const Anomaly& a : source.anomalies) {
    anomalies.push_back({{"kind", anomalyKind(a.kind)},
                         {"frame", a.frame},
                         {"message", a.message},
                         {"skipped", anomalyDropped(a, source.fileFrameOffset)}});
  }
  out["anomalies"] = std::move(anomalies);

  Json framePositions = Json::object();
  for (int fileFrame : args.frames) {
    const int f = fileFrame - source.fileFrameOffset;
    const std::vector<Eigen::Vector3d> positions = fk.frame(f);
    Json pose = Json::object();
    for (int j = 0; j < n; ++j) {
      // In the file's own axes, as its numbers are.
      const Eigen::Vector3d p = toFileAxes(positions[static_cast<size_t>(j)], source.fileUp);
      pose[motion.skeleton().joint(j).name] = {p.x(), p.y(), p.z()};
    }
    framePositions[std::to_string(fileFrame)] = std::move(pose);
  }
  out["positions"] = std::move(framePositions);
  analysisViews(file, args, out, report.errors);
  if (!report.errors.empty()) {
    report.ok = false;
    out["ok"] = false;
    std::string all;
    for (const auto& e : report.errors) all += (all.empty() ? "" : "; ") + e;
    out["error"] = all;
  }
}

void printContacts(const Json& c, std::ostream& out) {
  out << "  contacts    as `stepgraph analyze` detects them (at " +
             fixedText(c["analysis_fps"].get<double>(), 1) + " fps), in file frames "
      << c["first_file_frame"].get<int>() << ".." << c["last_file_frame"].get<int>()
      << " (on-off, inclusive: an annotation's on_frame/off_frame"
      << (c.contains("c3d_first_frame") ? "; stored frames, C3D frame = stored + " +
                                              std::to_string(c["c3d_first_frame"].get<int>())
                                        : std::string())
      << ")" << (c.contains("take") ? "; take " + c["take"].get<std::string>() : std::string())
      << "\n";
  for (const char* foot : {"left", "right"}) {
    out << "    " << foot << (foot[0] == 'l' ? "      " : "     ");
    std::string line;
    for (const auto& i : c[foot]) {
      line += (line.empty() ? "" : ", ") + std::to_string(i["on_frame"].get<int>()) + "-" +
              std::to_string(i["off_frame"].get<int>());
    }
    out << (line.empty() ? "none" : line) << "\n";
  }
  out << "  steps       " << c["steps"].size() << " (file frames, strike to strike)\n";
  for (const auto& s : c["steps"]) {
    const std::string rest = s["rest"].get<std::string>();
    char line[160];
    std::snprintf(line, sizeof line, "    %-3d %-5s %6d-%-6d %5.2f m/s  %s%s\n",
                  s["index"].get<int>(), s["foot"].get<std::string>().c_str(),
                  s["start_frame"].get<int>(), s["end_frame"].get<int>(),
                  s["speed_mps"].get<double>(), s["class"].get<std::string>().c_str(),
                  rest.empty() ? "" : ("  (" + rest + " rest)").c_str());
    out << line;
  }
  for (const auto& w : c["warnings"]) out << "    warning: " << w.get<std::string>() << "\n";
}

std::string summaryLine(const Json& s) {
  if (s["events"].get<int>() == 0) return "none";
  if (s["matched"].get<int>() == 0)
    return "none of " + std::to_string(s["events"].get<int>()) + " matched";
  const double median = s["median_ms"].get<double>();
  return "median |offset| " + fixedText(s["median_abs_ms"].get<double>(), 1) + " ms (" +
         fixedText(s["median_abs_frames"].get<double>(), 1) + " frames), max " +
         fixedText(s["max_abs_ms"].get<double>(), 1) + " ms (" +
         fixedText(s["max_abs_frames"].get<double>(), 1) + " frames), median " +
         (median > 0 ? "+" : "") + fixedText(median, 1) + " ms; " +
         std::to_string(s["matched"].get<int>()) + " of " + std::to_string(s["events"].get<int>()) +
         " matched";
}

void printEvents(const Json& c, std::ostream& out) {
  out << "  lab events  against the detector (at " << fixedText(c["analysis_fps"].get<double>(), 1)
      << " fps; file " << fixedText(c["file_fps"].get<double>(), 1)
      << " Hz): offset = detected - lab, positive = late\n";
  if (c["events"].empty()) out << "    the file holds no foot strike or foot off events\n";
  for (const auto& e : c["events"]) {
    char line[256];
    std::string offset = e["in_take"].get<bool>() ? "no detected event within 200 ms"
                                                  : "outside the analysed frames";
    if (e["matched"].get<bool>()) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "detected %8.3f s  %+7.1f ms  %+5.1f frames",
                    e["detected_s"].get<double>(), e["offset_ms"].get<double>(),
                    e["offset_frames"].get<double>());
      offset = buf;
    }
    std::snprintf(line, sizeof line, "    %-5s %-11s %-14s frame %-6d %8.3f s  %s\n",
                  e["foot"].get<std::string>().c_str(), e["kind"].get<std::string>().c_str(),
                  io::printable(e["label"].get<std::string>()).substr(0, 14).c_str(),
                  e["file_frame"].get<int>(), e["event_s"].get<double>(), offset.c_str());
    out << line;
  }
  out << "    strikes     " << summaryLine(c["strikes"]) << "\n";
  out << "    foot offs   " << summaryLine(c["foot_offs"]) << "\n";
}

void printGait(const Json& g, std::ostream& out) {
  auto num = [](const Json& v, int digits) {
    return v.is_null() ? std::string("-") : fixedText(v.get<double>(), digits);
  };
  out << "  gait        " << g["steps"].size() << " steps, " << g["complete_steps"].get<int>()
      << " complete (at " << fixedText(g["analysis_fps"].get<double>(), 1)
      << " fps; docs/gait.md)\n";
  out << "    step  frames         foot   length  width  time   cadence  stance%  dsupp%  speed  "
         "partial\n";
  for (const auto& s : g["steps"]) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "    %-4d  %6d-%-6d  %-5s  %6s  %5s  %5s  %7s  %7s  %6s  %5s  %s\n",
                  s["index"].get<int>(), s["start_frame"].get<int>(), s["end_frame"].get<int>(),
                  s["foot"].get<std::string>().c_str(), num(s["step_length_m"], 3).c_str(),
                  num(s["step_width_m"], 3).c_str(), num(s["step_time_s"], 3).c_str(),
                  num(s["cadence_steps_per_min"], 1).c_str(), num(s["stance_pct"], 1).c_str(),
                  num(s["double_support_pct"], 1).c_str(), num(s["speed_mps"], 2).c_str(),
                  s["partial"].get<std::string>().c_str());
    out << line;
  }
  out << "    mean (sd) over the complete steps:\n";
  for (const auto& [key, st] : g["summary"].items()) {
    if (st["count"].get<int>() == 0) continue;
    out << "      " << key << "  " << num(st["mean"], 3) << " (" << num(st["sd"], 3) << "), n "
        << st["count"].get<int>() << "\n";
  }
  out << "    symmetry index %: step length " << num(g["symmetry_pct"]["step_length"], 1)
      << ", step time " << num(g["symmetry_pct"]["step_time"], 1) << ", stance "
      << num(g["symmetry_pct"]["stance"], 1) << "\n";
  if (g["norms"].is_null()) {
    out << "    norms       none for action '" << g["action"].get<std::string>() << "'\n";
  } else {
    out << "    norms       " << g["norms"].get<std::string>() << " ("
        << g["context"].get<std::string>() << ")" << (g["flags"].empty() ? ": within them" : "")
        << "\n";
    for (const auto& f : g["flags"]) out << "      - " << f.get<std::string>() << "\n";
  }
}

void printHuman(const Json& r, std::ostream& out) {
  out << r["file"].get<std::string>() << "\n";
  if (r.contains("format") && r["format"] == "c3d") {
    printC3dHuman(r, out);
  } else if (r.contains("format")) {
    const int frames = r["frames"].get<int>();
    const int first = r["first_file_frame"].get<int>();
    const double dt = r["frame_time_s"].get<double>();
    out << "  format      " << r["format"].get<std::string>() << "\n";
    out << "  frames      " << frames << " (file frames " << first << ".." << first + frames - 1
        << " of " << r["file_frames"].get<int>() << "), " << generalText(dt) << " s per frame ("
        << fixedText(1.0 / dt, 1) << " fps), " << fixedText(r["duration_s"].get<double>(), 3)
        << " s\n";
    out << "  units       " << r["units_guess"].get<std::string>() << ": "
        << generalText(r["unit_scale_m"].get<double>()) << " m per file unit; up "
        << r["up_axis"].get<std::string>() << " (" << r["up_choice"].get<std::string>()
        << "); height " << fixedText(r["height_m"].get<double>(), 3) << " m\n";
    int animated = 0, sites = 0, channels = 0;
    for (const auto& j : r["joints"]) {
      sites += j["end_site"].get<bool>() ? 1 : 0;
      animated += j["channels"].empty() ? 0 : 1;
      channels += static_cast<int>(j["channels"].size());
    }
    out << "  skeleton    " << r["joints"].size() << " joints (" << animated << " animated, "
        << sites << " end sites), " << channels << " channels\n";
    const auto& speed = r["root_speed_mps"];
    const int from = speed["from_file_frame"].get<int>();
    out << "  root speed  mean " << fixedText(speed["mean"].get<double>(), 3) << " m/s, max "
        << fixedText(speed["max"].get<double>(), 3) << " m/s (horizontal, joint "
        << speed["joint"].get<std::string>()
        << (from > first
                ? "; from file frame " + std::to_string(from) + ", the frames before look anomalous"
                : std::string())
        << ")\n";
    if (!r["warnings"].empty()) {
      out << "  warnings\n";
      for (const auto& w : r["warnings"]) out << "    - " << w.get<std::string>() << "\n";
    }
    if (!r["notes"].empty()) {
      out << "  handled\n";
      for (const auto& n : r["notes"]) out << "    - " << n.get<std::string>() << "\n";
    }
    out << "  joints\n";
    // Indented by depth (joints are stored parents first, names are unique). The indent stops
    // growing at kMaxIndentLevels, and deeper joints say their depth instead, so the output
    // stays linear in the number of joints (100,000 nested joints once printed 10 GB).
    constexpr int kMaxIndentLevels = 32;
    std::unordered_map<std::string, int> depthOf;
    for (const auto& j : r["joints"]) {
      int d = 0;
      if (!j["parent"].is_null()) {
        const auto it = depthOf.find(j["parent"].get<std::string>());
        if (it != depthOf.end()) d = it->second + 1;
      }
      const std::string& name = j["name"].get_ref<const std::string&>();
      depthOf.emplace(name, d);
      out << "    " << std::string(static_cast<size_t>(2 * std::min(d, kMaxIndentLevels)), ' ');
      if (d > kMaxIndentLevels) out << "[depth " << d << "] ";
      out << name;
      if (j["end_site"].get<bool>()) out << " (end site)";
      for (const auto& c : j["channels"]) out << " " << c.get<std::string>();
      out << "\n";
    }
    for (const auto& [frame, joints] : r["positions"].items()) {
      out << "  positions at file frame " << frame << " (m)\n";
      for (const auto& [name, p] : joints.items()) {
        out << "    " << name << "  " << fixedText(p[0].get<double>(), 6) << " "
            << fixedText(p[1].get<double>(), 6) << " " << fixedText(p[2].get<double>(), 6) << "\n";
      }
    }
  }
  if (r.contains("contacts")) printContacts(r["contacts"], out);
  if (r.contains("lab_events")) printEvents(r["lab_events"], out);
  if (r.contains("gait")) printGait(r["gait"], out);
  if (r.contains("error")) out << "  error       " << r["error"].get<std::string>() << "\n";
}

int runInspect(const InspectArgs& args) {
  Json all = Json::array();
  bool dataError = false, usageError = false;
  for (size_t i = 0; i < args.files.size(); ++i) {
    setCurrentFile(args.files[i]);
    const FileReport report = inspectFile(args.files[i], args);
    for (const auto& e : report.errors) std::cerr << "stepgraph inspect: " << e << "\n";
    (report.usageError ? usageError : dataError) |= !report.ok;
    if (args.json) {
      all.push_back(report.json);
    } else {
      if (i > 0) std::cout << "\n";
      printHuman(report.json, std::cout);
    }
  }
  // Names and messages come from the files: invalid UTF-8 becomes U+FFFD rather than an
  // exception (JSON holds UTF-8 only).
  if (args.json) std::cout << all.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  std::cout.flush();
  // A file that failed is a data error (1); a --frame a file does not have, a usage error (2).
  return dataError ? 1 : usageError ? 2 : 0;
}

}  // namespace

void addInspectCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<InspectArgs>();
  auto* cmd = app.add_subcommand(
      "inspect", "Show what motion files hold (BVH, ASF/AMC, C3D) and how stepgraph reads them");
  cmd->add_option("files", args->files,
                  "Motion files: .bvh, .amc (skeleton: the .asf next to it), .asf, .c3d (lab "
                  "markers; --frame takes its own frame numbers)")
      ->required();
  cmd->add_flag("--json", args->json, "One JSON object per file, in a JSON array on stdout");
  cmd->add_option(
         "--frame", args->frames,
         "World joint positions (metres, file axes) at this 0-based file frame; repeatable")
      ->check(wholeNumber(0))
      ->allow_extra_args(false);
  cmd->add_option("--unit-scale", args->unitScaleM,
                  "Metres per file unit, overriding the unit guessed from skeleton height")
      ->check(finiteNumber(0.0, io::kMaxUnitScaleM, /*minOpen=*/true));
  addUpOption(cmd, args->up,
              "The files' up axis (default auto: detected from the data, +Y when it does not "
              "tell)");
  cmd->add_option("--frame-time", args->frameTimeS,
                  "Seconds per frame, overriding the file's (AMC default: 1/120 s)")
      ->check(finiteNumber(0.0, kUnbounded, /*minOpen=*/true));
  auto* skip = cmd->add_option("--skip-frames", args->skipFrames,
                               "Drop this many leading file frames (e.g. the CMU BVH T-pose "
                               "frame 0; with --contacts, default: as the analysis skips them)")
                   ->check(wholeNumber(0));
  cmd->add_flag("--contacts", args->contacts,
                "The foot contacts and steps `stepgraph analyze` detects, in file frames (for "
                "annotations, docs/annotations.md)");
  cmd->add_flag("--events", args->events,
                "A marker take's gait events (Foot Strike / Foot Off) against the detector's "
                "strikes and contact ends: offset per event in ms and frames, median and max");
  cmd->add_flag("--gait", args->gait,
                "The take's gait parameters per step (step length and width, times, cadence, "
                "stance, double support), their means and the norms' flags (docs/gait.md)");
  addAnalysisFlags(cmd, args->flags, kConfigFlag | kNoResampleFlag,
                   "; with --contacts, --events, --gait");
  cmd->add_option("--manifest", args->manifest,
                  "With --contacts: load the file as this manifest's row does (frame time, "
                  "skipped frames, frame range, per-take overrides)");
  cmd->add_option("--skeleton", args->skeleton,
                  "The .asf skeleton of .amc files (default: the "
                  ".asf in the same folder)");
  cmd->callback([args, skip, &exitCode] {
    args->skipFramesGiven = skip->count() > 0;
    if (!readAnalysisFlags("inspect", args->flags, args->analysis)) {
      exitCode = 2;
      return;
    }
    exitCode = runInspect(*args);
  });
}

}  // namespace stepgraph::cli
