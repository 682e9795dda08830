// The synthesis report's overlay reader (SynthesisReportReader.h).
#include "stepgraph/io/SynthesisReportReader.h"

#include <cmath>
#include <cstdio>

#include "JsonRead.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace {

using nlohmann::json;

// A speed: absent or null (not measured) adds no point; anything else must be a finite number
// of a plausible magnitude, or the report is not one stepgraph wrote.
void addPoint(SpeedProfile& profile, const json& step, const char* key, double x,
              const std::string& file, const std::string& where) {
  const auto it = step.find(key);
  if (it == step.end() || it->is_null()) return;
  if (!it->is_number() || !std::isfinite(it->get<double>()) ||
      std::abs(it->get<double>()) > limits().valueMagnitude) {
    throw ParseError(file, 0, where + "." + key + ": expected a speed in m/s (a number) or null");
  }
  profile.alignedStep.push_back(x);
  profile.speedMps.push_back(it->get<double>());
}

std::string text(const json& doc, const char* key, const std::string& file) {
  const auto it = doc.find(key);
  if (it == doc.end()) return {};
  if (!it->is_string()) throw ParseError(file, 0, std::string(key) + ": expected text");
  return it->get<std::string>();
}

double number(const json& doc, const char* key, const std::string& file, bool* present) {
  const auto it = doc.find(key);
  *present = it != doc.end() && !it->is_null();
  if (!*present) return 0.0;
  if (!it->is_number() || !std::isfinite(it->get<double>()))
    throw ParseError(file, 0, std::string(key) + ": expected a number");
  return it->get<double>();
}

}  // namespace

SynthesisOverlay synthesisOverlayFromJson(std::string_view input, const std::string& file) {
  const json doc = detail::parseJsonStrict<json>(input, file, /*allowComments=*/false);
  if (!doc.is_object()) throw ParseError(file, 1, "expected a JSON object (a synthesis report)");
  const std::string schema = text(doc, "schema", file);
  if (schema.rfind("stepgraph.synthesis/", 0) != 0) {
    throw ParseError(file, 0, "schema '" + schema + "': expected \"stepgraph.synthesis/1\"");
  }
  const auto steps = doc.find("steps");
  if (steps == doc.end() || !steps->is_array() || steps->empty()) {
    throw ParseError(file, 0, "no \"steps\" array (expected one entry per synthesised step)");
  }
  SynthesisOverlay overlay;
  overlay.origin = text(doc, "origin", file);
  overlay.target = text(doc, "target", file);
  overlay.achieved.label = "synthesised";
  overlay.requested.label = "requested (scaled mean)";
  overlay.linear.label = "linear baseline";
  int index = 0;
  for (const json& step : *steps) {
    const std::string where = "steps[" + std::to_string(index) + "]";
    if (!step.is_object()) throw ParseError(file, 0, where + ": expected an object");
    const auto aligned = step.find("aligned_step");
    // Bounded like the lookup table's steps, so the chart never spans absurd step ranges.
    if (aligned == step.end() || !aligned->is_number_integer() ||
        std::abs(aligned->get<long long>()) > limits().frames) {
      throw ParseError(file, 0,
                       where + ": expected an integer \"aligned_step\" within the frames limit");
    }
    const double x = static_cast<double>(aligned->get<long long>());
    addPoint(overlay.achieved, step, "achieved_mps", x, file, where);
    addPoint(overlay.requested, step, "wanted_mps", x, file, where);
    addPoint(overlay.linear, step, "linear_mps", x, file, where);
    ++index;
  }
  if (overlay.achieved.empty() && overlay.requested.empty()) {
    throw ParseError(file, 0, "no step has \"achieved_mps\" or \"wanted_mps\"");
  }
  bool hasFrom = false, hasTo = false, hasLambda = false;
  const double from = number(doc, "v_from_mps", file, &hasFrom);
  const double to = number(doc, "v_to_mps", file, &hasTo);
  const double lambda = number(doc, "lambda", file, &hasLambda);
  char line[256];
  if (hasLambda) {
    std::snprintf(line, sizeof line, "%s %.2f m/s > %s %.2f m/s, lambda %.3f",
                  overlay.origin.c_str(), from, overlay.target.c_str(), to, lambda);
  } else {
    std::snprintf(line, sizeof line, "%s %.2f m/s > %s %.2f m/s", overlay.origin.c_str(), from,
                  overlay.target.c_str(), to);
  }
  overlay.description = line;
  return overlay;
}

SynthesisOverlay readSynthesisOverlay(const std::filesystem::path& path) {
  return synthesisOverlayFromJson(readFileText(path), path.string());
}

}  // namespace stepgraph::io
