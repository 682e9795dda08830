#include "stepgraph/io/SynthesisReport.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::io {

namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN or Inf: write null rather than an invalid document.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

// The synthesis's own account of its motion in memory: what the foot lock did (skating before
// and after it, the frames it could not reach and why), ground penetration, the lock's spans
// (contacts). The quality users judge is the "quality" section, measured on the file as written.
Json metricsJson(const SynthesisResult& r) {
  const QualityMetrics& m = r.metrics;
  Json j;
  j["skating_mean_cm"] = number(m.meanSlideCm);
  j["skating_max_cm"] = number(m.maxSlideCm);
  j["skating_before_ik_mean_cm"] = number(r.meanSlideBeforeIkCm);
  j["skating_before_ik_max_cm"] = number(r.maxSlideBeforeIkCm);
  j["contacts"] = Json::array();
  for (const ContactSlide& c : m.contacts) {
    j["contacts"].push_back({{"foot", footName(c.foot)},
                             {"first_frame", c.firstFrame},
                             {"last_frame", c.lastFrame},
                             {"slide_cm", number(c.slideCm)}});
  }
  j["penetration_max_cm"] = number(m.penetrationMaxCm);
  j["penetration_frame_ratio"] = number(m.penetrationFrameRatio);
  j["finite"] = m.finite;
  Json misses = Json::array();
  for (const FootLockMiss& miss : r.footLock.misses) {
    misses.push_back({{"foot", footName(miss.foot)},
                      {"frame", miss.frame},
                      {"residual_cm", number(miss.residualCm)},
                      {"why", ikMissName(miss.why)}});
  }
  j["foot_lock"] = {{"applied", r.footLocked},
                    {"contacts", r.footLock.contacts},
                    {"locked_frames", r.footLock.lockedFrames},
                    {"unreached_frames", r.footLock.unreachedFrames},
                    {"max_residual_cm", number(r.footLock.maxResidualCm)},
                    {"max_pelvis_drop_cm", number(r.footLock.maxPelvisDropCm)},
                    {"unreached", std::move(misses)}};
  return j;
}

Json rankingJson(const StepRanking& ranking) {
  Json j;
  j["candidates"] = ranking.candidates;
  j["broke_rules"] = ranking.brokeRules;
  j["rules_relaxed"] = ranking.rulesRelaxed;
  j["chosen"] = ranking.chosen;
  j["choice_cost_mps"] = number(ranking.choiceCostMps);
  j["reach_mps"] = number(ranking.reachMps);
  j["reaches"] = ranking.reaches;
  j["best"] = Json::array();
  for (const RankedClip& c : ranking.best) {
    j["best"].push_back({{"take", c.take.name()},
                         {"start_frame", c.startFrame},
                         {"end_frame", c.endFrame},
                         {"action", c.action},
                         {"speed_mps", number(c.speedMps)},
                         {"clip_index", c.clip},
                         {"cost_mps", number(c.costMps)},
                         {"speed", number(c.speedCost)},
                         {"action", number(c.actionCost)},
                         {"phase", number(c.phaseCost)},
                         {"gait", number(c.gaitCost)},
                         {"flight", number(c.flightCost)},
                         {"seam", number(c.seamCost)},
                         {"bonus", number(c.bonus)},
                         {"rule", c.rule}});
  }
  return j;
}

}  // namespace

std::string synthesisReportToJson(const SynthesisResult& r, const SynthesisReportContext& context) {
  Json j;
  j["schema"] = kSynthesisReportSchema;
  j["origin"] = r.origin;
  j["target"] = r.target;
  j["profile"] = profileKindName(r.request.profile);
  j["v_from_mps"] = number(r.request.vFromMps);
  j["v_to_mps"] = number(r.request.vToMps);
  j["lambda"] = number(r.profile.lambda);
  j["frame_time_s"] = number(r.frameTimeS);
  j["requested_v_from_mps"] = number(r.requested.vFromMps);
  j["requested_v_to_mps"] = number(r.requested.vToMps);
  j["clamped"] =
      r.requested.vFromMps != r.request.vFromMps || r.requested.vToMps != r.request.vToMps;
  j["offset_fallback"] = r.profile.offsetFallback;
  j["frames"] = r.motion.frameCount();
  j["lead_hold_frames"] = r.leadHoldFrames;
  j["tail_hold_frames"] = r.tailHoldFrames;
  j["duration_s"] = number(r.motion.durationS());
  j["table"] = context.tablePath;
  j["motion_file"] = context.motionPath;
  j["reference_take"] = r.referenceTake.id;
  j["reference_mirrored"] = r.referenceTake.mirrored;
  j["step_window"] = {
      {"first_aligned_step", r.window.firstAligned},
      {"last_aligned_step", r.window.lastAligned},
      {"nearest_take", r.window.nearestTake ? r.window.nearestTake->name() : std::string()},
      {"nearest_target_mps", number(r.window.nearestTargetMps)},
      {"from_takes", r.window.fromTakes}};
  j["steps"] = Json::array();
  for (const SynthesizedStep& s : r.steps) {
    Json step;
    step["step"] = s.plan.step;
    step["aligned_step"] = s.plan.alignedStep;
    step["action"] = s.plan.action;
    step["rest"] = restKindName(s.plan.rest);
    step["foot"] = footName(s.plan.foot);
    step["wanted_mps"] = number(s.plan.wantedMps);
    step["achieved_mps"] = number(s.achievedMps);
    step["linear_mps"] = number(s.plan.linearMps);
    step["graph_mean_mps"] = number(s.plan.graphMeanMps);
    step["clips"] = Json::array();
    for (const SynthesizedClip& c : s.clips) {
      step["clips"].push_back({{"take", c.take.id},
                               {"mirrored", c.take.mirrored},
                               {"start_frame", c.startFrame},
                               {"end_frame", c.endFrame},
                               {"weight", number(c.weight)},
                               {"speed_mps", number(c.speedMps)},
                               {"clip_index", c.clipIndex}});
    }
    step["enclosed"] = s.plan.clips.enclosed;
    step["start_frame"] = s.startFrame;
    step["end_frame"] = s.endFrame;
    step["source_mps"] = number(s.sourceMps);
    step["speed_scale"] = number(s.speedScale);
    step["time_scale"] = number(s.timeScale);
    step["flight_s"] = number(s.flightS);
    step["reach_mps"] = number(s.reachMps);
    step["note"] = s.note;
    step["ranking"] = rankingJson(s.plan.ranking);
    j["steps"].push_back(std::move(step));
  }
  j["seams"] = r.seamFrames;
  j["seam_halflife_s"] = number(r.seamHalflifeS);
  j["rest_at_start"] = r.restAtStart;
  j["rest_at_end"] = r.restAtEnd;
  j["metrics"] = metricsJson(r);
  if (context.quality) {
    j["quality"] = Json::parse(
        motionQualityToJson(*context.quality, context.expectations, context.qualitySource));
  }
  j["excluded_takes"] = r.excludedLayouts;
  j["warnings"] = r.warnings;
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void writeSynthesisReport(const SynthesisResult& result, const std::filesystem::path& path,
                          const SynthesisReportContext& context) {
  writeFileAtomic(path, synthesisReportToJson(result, context));
}

}  // namespace stepgraph::io
