#include "stepgraph/views/SynthesisOverlay.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::views {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw OverlayError(file + ": " + message);
}

void addPoint(SpeedProfile& profile, const nlohmann::json& step, const char* key, double x) {
  const auto it = step.find(key);
  if (it == step.end() || it->is_null()) return;
  if (!it->is_number()) return;
  profile.alignedStep.push_back(x);
  profile.speedMps.push_back(it->get<double>());
}

}  // namespace

SynthesisOverlay synthesisOverlayFromJson(std::string_view text, const std::string& displayName) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into the line users can look at.
    const size_t offset = std::min(e.byte, text.size());
    int line = 1;
    for (size_t i = 0; i + 1 < offset; ++i) line += text[i] == '\n' ? 1 : 0;
    throw OverlayError(displayName + ":" + std::to_string(line) +
                       ": not valid JSON (expected a synthesis report)");
  }
  if (!doc.is_object()) fail(displayName, "expected a JSON object (a synthesis report)");
  const std::string schema = doc.value("schema", std::string());
  if (schema.rfind("stepgraph.synthesis/", 0) != 0) {
    fail(displayName, "schema '" + schema + "': expected \"stepgraph.synthesis/1\"");
  }
  const auto steps = doc.find("steps");
  if (steps == doc.end() || !steps->is_array() || steps->empty()) {
    fail(displayName, "no \"steps\" array (expected one entry per synthesised step)");
  }
  SynthesisOverlay overlay;
  overlay.origin = doc.value("origin", std::string());
  overlay.target = doc.value("target", std::string());
  overlay.achieved.label = "synthesised";
  overlay.requested.label = "requested (scaled mean)";
  overlay.linear.label = "linear baseline";
  int index = 0;
  for (const auto& step : *steps) {
    if (!step.is_object()) fail(displayName, "steps[" + std::to_string(index) + "]: not an object");
    const auto aligned = step.find("aligned_step");
    // Bounded like the lookup table's steps, so the chart never spans absurd step ranges.
    if (aligned == step.end() || !aligned->is_number_integer() ||
        std::abs(aligned->get<long long>()) > limits().frames) {
      fail(displayName, "steps[" + std::to_string(index) + "]: missing integer \"aligned_step\"");
    }
    const double x = aligned->get<int>();
    addPoint(overlay.achieved, step, "achieved_mps", x);
    addPoint(overlay.requested, step, "wanted_mps", x);
    addPoint(overlay.linear, step, "linear_mps", x);
    ++index;
  }
  if (overlay.achieved.empty() && overlay.requested.empty()) {
    fail(displayName, "no step has \"achieved_mps\" or \"wanted_mps\"");
  }
  char line[256];
  const double from = doc.value("v_from_mps", 0.0), to = doc.value("v_to_mps", 0.0);
  if (doc.contains("lambda") && doc["lambda"].is_number()) {
    std::snprintf(line, sizeof line, "%s %.2f m/s > %s %.2f m/s, lambda %.3f",
                  overlay.origin.c_str(), from, overlay.target.c_str(), to,
                  doc["lambda"].get<double>());
  } else {
    std::snprintf(line, sizeof line, "%s %.2f m/s > %s %.2f m/s", overlay.origin.c_str(), from,
                  overlay.target.c_str(), to);
  }
  overlay.description = line;
  return overlay;
}

bool overlayMatches(const SynthesisOverlay& overlay, const std::string& origin,
                    const std::string& target) {
  if (overlay.origin.empty() && overlay.target.empty()) return true;
  return overlay.origin == origin && overlay.target == target;
}

SynthesisOverlay readSynthesisOverlay(const std::filesystem::path& path) {
  std::string text;
  try {
    text = io::readFileText(path);  // regular files within the size limit only
  } catch (const io::ParseError& e) {
    throw OverlayError(e.what());
  }
  return synthesisOverlayFromJson(text, path.string());
}

}  // namespace stepgraph::views
