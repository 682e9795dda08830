// The synthesis report's "quality" section: what the motion as written does (MotionQuality.h),
// and how that compares with the acceptance thresholds (SynthesisAcceptance.h).
#include <cmath>
#include <nlohmann/json.hpp>

#include "stepgraph/io/SynthesisReport.h"

namespace stepgraph::io {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json optionalNumber(const std::optional<double>& v) {
  return v ? number(*v) : Json(nullptr);
}

Json endJson(const EndQuality& e) {
  return {{"window_s", number(e.windowS)},
          {"mean_speed_mps", number(e.meanSpeedMps)},
          {"max_speed_mps", number(e.maxSpeedMps)},
          {"both_feet_down", e.bothFeetDown}};
}

Json kneeJson(const KneeQuality& k) {
  return {{"min_flexion_deg", number(k.minFlexionDeg)},
          {"max_flexion_deg", number(k.maxFlexionDeg)},
          {"min_planted_flexion_deg", number(k.minPlantedFlexionDeg)}};
}

}  // namespace

std::string motionQualityToJson(const MotionQuality& q, const QualityExpectations& expectations,
                                const std::string& source) {
  Json j;
  j["measured_on"] = source;
  j["frames"] = q.frames;
  j["frame_time_s"] = number(q.frameTimeS);
  j["redetected_steps"] = q.redetectedSteps;
  j["flights"] = Json::array();
  for (const FlightQuality& f : q.flights) {
    j["flights"].push_back({{"first_frame", f.firstFrame},
                            {"last_frame", f.lastFrame},
                            {"duration_s", number(f.durationS)},
                            {"gravity_mps2", optionalNumber(f.gravityMps2)},
                            {"fit_rms_m", number(f.fitRmsM)}});
  }
  j["flight_gravity_min_mps2"] = optionalNumber(q.minFlightGravityMps2());
  j["flight_gravity_max_mps2"] = optionalNumber(q.maxFlightGravityMps2());
  j["heading_drift_deg"] = number(q.headingDriftDeg);
  j["path_turn_deg"] = number(q.pathTurnDeg);
  j["max_facing_vs_travel_deg"] = number(q.maxFacingVsTravelDeg);
  j["interior_acceleration_p99_mps2"] = number(q.interiorAccelerationP99Mps2);
  j["interior_jerk_p99_mps3"] = number(q.interiorJerkP99Mps3);
  j["max_seam_acceleration_ratio"] = number(q.maxSeamAccelerationRatio);
  j["max_seam_jerk_ratio"] = number(q.maxSeamJerkRatio);
  j["seams"] = Json::array();
  for (const SeamQuality& s : q.seams) {
    j["seams"].push_back({{"frame", s.frame},
                          {"acceleration_mps2", number(s.accelerationMps2)},
                          {"acceleration_ratio", number(s.accelerationRatio)},
                          {"jerk_mps3", number(s.jerkMps3)},
                          {"jerk_ratio", number(s.jerkRatio)},
                          {"joint", s.joint}});
  }
  j["knees"] = {{"left", kneeJson(q.leftKnee)},
                {"right", kneeJson(q.rightKnee)},
                {"min_flexion_deg", number(q.minKneeFlexionDeg())},
                {"min_planted_flexion_deg", number(q.minPlantedKneeFlexionDeg())}};
  Json misses = Json::array();
  for (const LockMiss& m : q.lock.misses)
    misses.push_back(
        {{"foot", footName(m.foot)}, {"frame", m.frame}, {"deviation_cm", number(m.deviationCm)}});
  j["foot_lock"] = {{"planted_frames", q.lock.plantedFrames},
                    {"missed_frames", q.lock.missedFrames},
                    {"max_deviation_cm", number(q.lock.maxDeviationCm)},
                    {"planted_from_redetected_contacts", q.lock.fromRedetectedContacts},
                    {"misses", std::move(misses)}};
  Json slides = Json::array();
  for (const ContactSlide& c : q.skating)
    slides.push_back({{"foot", footName(c.foot)},
                      {"first_frame", c.firstFrame},
                      {"last_frame", c.lastFrame},
                      {"slide_cm", number(c.slideCm)}});
  j["skating"] = {{"mean_cm", number(q.meanSkatingCm)},
                  {"max_cm", number(q.maxSkatingCm)},
                  {"contacts", std::move(slides)}};
  j["steps"] = Json::array();
  for (const StepSpeedQuality& s : q.steps) {
    j["steps"].push_back({{"step", s.index},
                          {"start_frame", s.startFrame},
                          {"end_frame", s.endFrame},
                          {"wanted_mps", number(s.wantedMps)},
                          {"achieved_mps", number(s.achievedMps)},
                          {"redetected", s.redetected},
                          {"redetected_start_frame", s.redetectedStart},
                          {"redetected_end_frame", s.redetectedEnd}});
  }
  j["start"] = endJson(q.start);
  j["end"] = endJson(q.end);
  Json checks = Json::array();
  const std::vector<AcceptanceCheck> verdict = checkAcceptance(q, expectations);
  for (const AcceptanceCheck& c : verdict)
    checks.push_back(
        {{"check", c.key}, {"met", c.met}, {"measured", c.measured}, {"limit", c.limit}});
  j["accepted"] = accepted(verdict);
  j["checks"] = std::move(checks);
  j["warnings"] = q.warnings;
  return j.dump(2, ' ', false, Json::error_handler_t::replace);
}

}  // namespace stepgraph::io
