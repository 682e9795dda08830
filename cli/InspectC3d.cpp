// `stepgraph inspect FILE.c3d` (InspectC3d.h).

#include "InspectC3d.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/MarkerTake.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/analytics/UpAxis.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::cli {

namespace {

using Json = nlohmann::ordered_json;

Json finiteOrNull(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

}  // namespace

void describeC3d(const std::string& file, const C3dInspectOptions& options, Json& out,
                 std::vector<std::string>& errors) {
  io::C3dReadOptions read;
  read.unitScaleM = options.unitScaleM;
  const io::C3dFile c3d = io::readC3dFile(file, read);
  const MarkerTake& take = c3d.take;
  const io::C3dFileInfo& info = c3d.info;

  out["ok"] = true;
  out["format"] = "c3d";
  out["processor"] = info.processor;
  out["storage"] = info.storage;
  out["parameter_block"] = info.parameterBlock;
  out["data_start_block"] = info.dataStartBlock;
  out["frames"] = take.frameCount();
  out["declared_frames"] = info.declaredFrames;
  out["held_frames"] = info.heldFrames;
  out["first_file_frame"] = take.firstFileFrame();
  out["last_file_frame"] = take.firstFileFrame() + take.frameCount() - 1;
  out["rate_hz"] = take.rateHz();
  out["frame_time_s"] = take.frameTimeS();
  out["duration_s"] = take.durationS();
  out["units"] = {{"file", take.source.unitsText},
                  {"unit_scale_m", take.source.unitScaleM},
                  {"choice", take.source.unitsChoice}};
  // Positions are reported as stored; the analysis turns them up (marker_set.up_axis).
  out["axes"] = "file axes";
  out["subjects"] = take.subjects;
  out["manufacturer"] = take.source.manufacturer;

  Json points = Json::array();
  std::map<std::string, int> kinds;
  for (int i = 0; i < take.pointCount(); ++i) {
    const PointTrack& p = take.point(i);
    ++kinds[pointKindName(p.kind)];
    points.push_back({{"label", p.label},
                      {"name", p.name},
                      {"subject", p.subject},
                      {"kind", pointKindName(p.kind)},
                      {"unit", p.fileUnit},
                      {"valid_frames", take.validFrameCount(i)}});
  }
  Json kindCounts = Json::object();
  for (const auto& [kind, count] : kinds) kindCounts[kind] = count;
  out["point_count"] = take.pointCount();
  out["point_kinds"] = std::move(kindCounts);
  out["points"] = std::move(points);

  Json events = Json::array();
  for (const TakeEvent& e : take.events) {
    events.push_back({{"label", e.label},
                      {"context", e.context},
                      {"side", eventSideName(e.side)},
                      {"kind", gaitEventKindName(e.kind)},
                      {"time_s", e.timeS},
                      {"file_frame", e.fileFrame},
                      {"in_take", e.fileFrame >= take.firstFileFrame() &&
                                      e.fileFrame < take.firstFileFrame() + take.frameCount()},
                      {"from_header", e.fromHeader}});
  }
  out["events"] = std::move(events);

  Json channels = Json::array();
  for (const AnalogChannel& c : take.analog.channels) {
    channels.push_back({{"label", c.label},
                        {"unit", c.unit},
                        {"scale", c.scale},
                        {"offset", c.offset},
                        {"gen_scale", c.genScale},
                        {"min", finiteOrNull(c.minValue)},
                        {"max", finiteOrNull(c.maxValue)}});
  }
  out["analog"] = {{"channels", take.analog.channels.size()},
                   {"rate_hz", take.analog.rateHz},
                   {"samples_per_frame", take.analog.samplesPerFrame},
                   {"values_per_frame", info.analogValuesPerFrame},
                   {"read", take.analog.read},
                   {"list", std::move(channels)}};
  out["warnings"] = take.source.warnings;
  out["notes"] = take.source.notes;

  Json positions = Json::object();
  const int first = take.firstFileFrame();
  for (const int fileFrame : options.frames) {
    const int f = fileFrame - first;
    if (f < 0 || f >= take.frameCount()) {
      errors.push_back(file + ": frame " + std::to_string(fileFrame) +
                       " does not exist: expected a C3D frame number " + std::to_string(first) +
                       ".." + std::to_string(first + take.frameCount() - 1));
      continue;
    }
    Json pose = Json::object();
    for (int i = 0; i < take.pointCount(); ++i) {
      const Eigen::Vector3d& p = take.position(f, i);
      pose[take.point(i).label] =
          take.valid(f, i) ? Json::array({p.x(), p.y(), p.z()}) : Json(nullptr);
    }
    positions[std::to_string(fileFrame)] = std::move(pose);
  }
  out["positions"] = std::move(positions);
  // How the analysis reads the take (MarkerMotion.h): its marker set, and the up axis found
  // from the data; or why it cannot.
  try {
    const Motion motion = markerMotion(take);
    const MarkerSource& m = *motion.source().markers;
    out["marker_set"] = {{"preset", m.preset},
                         {"roles", m.roles},
                         {"up_axis", upDirectionName(motion.source().fileUp)},
                         {"up_choice", motion.source().upChoice},
                         {"long_gaps", m.gaps.size()},
                         {"bridged_gaps", m.bridgedGaps}};
  } catch (const std::exception& e) {
    out["marker_set"] = {{"error", e.what()}};
  }
}

void printC3dHuman(const Json& r, std::ostream& out) {
  const int frames = r["frames"].get<int>();
  const int first = r["first_file_frame"].get<int>();
  out << "  format      c3d (" << r["processor"].get<std::string>() << ", "
      << r["storage"].get<std::string>() << "; parameters at block "
      << r["parameter_block"].get<int>() << ", data at block " << r["data_start_block"].get<int>()
      << ")\n";
  out << "  frames      " << frames << " (file frames " << first << ".."
      << r["last_file_frame"].get<int>() << "; declared " << r["declared_frames"].get<int>()
      << ", held " << r["held_frames"].get<int>() << "), "
      << generalText(r["rate_hz"].get<double>()) << " Hz, "
      << fixedText(r["duration_s"].get<double>(), 3) << " s\n";
  const auto& units = r["units"];
  const std::string fileUnit = units["file"].get<std::string>();
  out << "  units       " << (fileUnit.empty() ? "(none given)" : fileUnit) << ": "
      << generalText(units["unit_scale_m"].get<double>()) << " m per file unit ("
      << units["choice"].get<std::string>() << "); axes: " << r["axes"].get<std::string>() << "\n";
  const auto& set = r["marker_set"];
  if (set.contains("error")) {
    out << "  marker set  none fits: " << io::printable(set["error"].get<std::string>()) << "\n";
  } else {
    out << "  marker set  " << io::printable(set["preset"].get<std::string>()) << ": "
        << io::printable(set["roles"].get<std::string>()) << "; up "
        << set["up_axis"].get<std::string>() << " (" << set["up_choice"].get<std::string>()
        << "); gaps " << set["bridged_gaps"].get<int>() << " bridged, "
        << set["long_gaps"].get<int>() << " long\n";
  }
  if (!r["subjects"].empty()) {
    std::string list;
    for (const auto& s : r["subjects"]) list += (list.empty() ? "" : ", ") + s.get<std::string>();
    out << "  subjects    " << list << "\n";
  }
  if (!r["manufacturer"].get<std::string>().empty())
    out << "  written by  " << r["manufacturer"].get<std::string>() << "\n";
  std::string kinds;
  for (const auto& [kind, count] : r["point_kinds"].items())
    kinds += (kinds.empty() ? "" : ", ") + std::to_string(count.get<int>()) + " " + kind;
  out << "  points      " << r["point_count"].get<int>() << " (" << kinds << ")\n";
  for (const auto& p : r["points"]) {
    char line[512];
    const std::string unit = p["unit"].get<std::string>();
    std::snprintf(line, sizeof line, "    %-28s %-8s %-6s %d/%d valid\n",
                  io::printable(p["label"].get<std::string>()).c_str(),
                  p["kind"].get<std::string>().c_str(), unit.empty() ? "-" : unit.c_str(),
                  p["valid_frames"].get<int>(), frames);
    out << line;
  }
  out << "  events      " << r["events"].size() << " (frame = round(time x rate) + 1)\n";
  for (const auto& e : r["events"]) {
    char line[512];
    const std::string side = e["side"].get<std::string>();
    std::snprintf(line, sizeof line, "    %-16s %-8s %-6s %-11s %8.3f s  frame %d%s\n",
                  io::printable(e["label"].get<std::string>()).c_str(),
                  e["from_header"].get<bool>() ? "header" : "EVENT",
                  side.empty() ? "-" : side.c_str(), e["kind"].get<std::string>().c_str(),
                  e["time_s"].get<double>(), e["file_frame"].get<int>(),
                  e["in_take"].get<bool>() ? "" : " (outside the take)");
    out << line;
  }
  const auto& analog = r["analog"];
  out << "  analog      " << analog["channels"].get<size_t>() << " channels";
  if (analog["channels"].get<size_t>() > 0) {
    out << " at " << generalText(analog["rate_hz"].get<double>()) << " Hz ("
        << analog["samples_per_frame"].get<int>() << " per frame), "
        << (analog["read"].get<bool>() ? "read" : "not read");
  }
  out << "\n";
  for (const auto& c : analog["list"]) {
    char line[512];
    std::snprintf(line, sizeof line, "    %-24s %-6s",
                  io::printable(c["label"].get<std::string>()).c_str(),
                  io::printable(c["unit"].get<std::string>()).c_str());
    out << line;
    if (!c["min"].is_null())
      out << " " << generalText(c["min"].get<double>()) << " .. "
          << generalText(c["max"].get<double>());
    out << "\n";
  }
  if (!r["warnings"].empty()) {
    out << "  warnings\n";
    for (const auto& w : r["warnings"]) out << "    - " << w.get<std::string>() << "\n";
  }
  if (!r["notes"].empty()) {
    out << "  handled\n";
    for (const auto& n : r["notes"]) out << "    - " << n.get<std::string>() << "\n";
  }
  for (const auto& [frame, pose] : r["positions"].items()) {
    out << "  positions at C3D frame " << frame << " (metres for markers, file axes)\n";
    for (const auto& [name, p] : pose.items()) {
      out << "    " << io::printable(name) << "  ";
      if (p.is_null()) {
        out << "(invalid)\n";
      } else {
        out << fixedText(p[0].get<double>(), 6) << " " << fixedText(p[1].get<double>(), 6) << " "
            << fixedText(p[2].get<double>(), 6) << "\n";
      }
    }
  }
}

}  // namespace stepgraph::cli
