// Named StepConfig parameters: one table maps keys to fields, so config files, per-take
// overrides and provenance records all use the same names.

#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph {

namespace {

struct NumberParam {
  const char* key;
  std::function<double&(StepConfig&)> field;
};

const std::vector<NumberParam>& numberParams() {
  static const std::vector<NumberParam> params = {
      {"contact.on_speed_mps", [](StepConfig& c) -> double& { return c.contact.onSpeedMps; }},
      {"contact.off_speed_mps", [](StepConfig& c) -> double& { return c.contact.offSpeedMps; }},
      {"contact.on_height_m", [](StepConfig& c) -> double& { return c.contact.onHeightM; }},
      {"contact.off_height_m", [](StepConfig& c) -> double& { return c.contact.offHeightM; }},
      {"contact.slide_speed_mps", [](StepConfig& c) -> double& { return c.contact.slideSpeedMps; }},
      {"contact.slide_height_m", [](StepConfig& c) -> double& { return c.contact.slideHeightM; }},
      {"contact.slide_max_up_speed_mps",
       [](StepConfig& c) -> double& { return c.contact.slideMaxUpSpeedMps; }},
      {"contact.speed_span_s", [](StepConfig& c) -> double& { return c.contact.speedSpanS; }},
      {"contact.median_window_s", [](StepConfig& c) -> double& { return c.contact.medianWindowS; }},
      {"contact.min_contact_s", [](StepConfig& c) -> double& { return c.contact.minContactS; }},
      {"contact.min_gap_s", [](StepConfig& c) -> double& { return c.contact.minGapS; }},
      {"contact.floor_quantile", [](StepConfig& c) -> double& { return c.contact.floorQuantile; }},
      {"contact.new_level_min_contact_s",
       [](StepConfig& c) -> double& { return c.contact.newLevelMinContactS; }},
      {"contact.weight_transfer_s",
       [](StepConfig& c) -> double& { return c.contact.weightTransferS; }},
      {"contact.still_speed_mps", [](StepConfig& c) -> double& { return c.contact.stillSpeedMps; }},
      {"contact.min_slide_contact_s",
       [](StepConfig& c) -> double& { return c.contact.minSlideContactS; }},
      {"classes.stand_max_speed_mps",
       [](StepConfig& c) -> double& { return c.classes.standMaxSpeedMps; }},
      {"classes.walk_max_speed_mps",
       [](StepConfig& c) -> double& { return c.classes.walkMaxSpeedMps; }},
      {"classes.jog_min_speed_mps",
       [](StepConfig& c) -> double& { return c.classes.jogMinSpeedMps; }},
      {"classes.run_min_speed_mps",
       [](StepConfig& c) -> double& { return c.classes.runMinSpeedMps; }},
      {"classes.jump_min_flight_s",
       [](StepConfig& c) -> double& { return c.classes.jumpMinFlightS; }},
      {"classes.jump_min_apex_rise_m",
       [](StepConfig& c) -> double& { return c.classes.jumpMinApexRiseM; }},
      {"classes.stair_min_rise_m",
       [](StepConfig& c) -> double& { return c.classes.stairMinRiseM; }},
      {"classes.stair_min_root_rise_m",
       [](StepConfig& c) -> double& { return c.classes.stairMinRootRiseM; }},
      {"min_strike_separation_s", [](StepConfig& c) -> double& { return c.minStrikeSeparationS; }},
      {"min_flight_s", [](StepConfig& c) -> double& { return c.minFlightS; }},
      {"rest.foot_speed_mps", [](StepConfig& c) -> double& { return c.rest.footSpeedMps; }},
      {"rest.window_s", [](StepConfig& c) -> double& { return c.rest.windowS; }},
      {"rest.max_travel_m", [](StepConfig& c) -> double& { return c.rest.maxTravelM; }},
      {"rest.min_s", [](StepConfig& c) -> double& { return c.rest.minS; }},
  };
  return params;
}

struct TextParam {
  const char* key;
  std::function<std::string&(StepConfig&)> field;
};

const std::vector<TextParam>& footParams() {
  static const std::vector<TextParam> params = {
      {"feet.left_ankle", [](StepConfig& c) -> std::string& { return c.feet.leftAnkle; }},
      {"feet.left_toe", [](StepConfig& c) -> std::string& { return c.feet.leftToe; }},
      {"feet.right_ankle", [](StepConfig& c) -> std::string& { return c.feet.rightAnkle; }},
      {"feet.right_toe", [](StepConfig& c) -> std::string& { return c.feet.rightToe; }},
  };
  return params;
}

constexpr const char* kJointsKey = "contact.joints";

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

std::vector<std::string> stepConfigKeys() {
  std::vector<std::string> keys;
  for (const auto& p : numberParams()) keys.emplace_back(p.key);
  keys.emplace_back(kJointsKey);
  for (const auto& p : footParams()) keys.emplace_back(p.key);
  return keys;
}

std::vector<std::pair<std::string, std::string>> stepConfigValues(const StepConfig& config) {
  StepConfig copy = config;  // the field accessors hand out mutable references
  std::vector<std::pair<std::string, std::string>> values;
  for (const auto& p : numberParams()) values.emplace_back(p.key, formatNumber(p.field(copy)));
  values.emplace_back(kJointsKey, contactJointsName(config.contact.joints));
  for (const auto& p : footParams()) values.emplace_back(p.key, p.field(copy));
  return values;
}

void setStepConfigValue(StepConfig& config, std::string_view key, std::string_view value) {
  for (const auto& p : numberParams()) {
    if (key != p.key) continue;
    // std::from_chars for double is not in every libstdc++ we build with; strtod on a copy.
    const std::string text(value);
    char* end = nullptr;
    const double number = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(number)) {
      throw std::invalid_argument("step config: '" + std::string(key) +
                                  "' expects a number, got '" + text + "'");
    }
    p.field(config) = number;
    return;
  }
  if (key == kJointsKey) {
    config.contact.joints = contactJointsFromName(std::string(value));
    return;
  }
  for (const auto& p : footParams()) {
    if (key != p.key) continue;
    p.field(config) = std::string(value);
    return;
  }
  std::string known;
  for (const std::string& k : stepConfigKeys()) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("step config: unknown key '" + std::string(key) +
                              "' (known keys: " + known + ")");
}

}  // namespace stepgraph
