#include "stepgraph/analytics/Anomalies.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stepgraph {

namespace {

// Mean angle (radians) between the local rotations of two frames, over animated joints.
double meanRotationChange(const Motion& motion, int a, int b) {
  double sum = 0.0;
  int count = 0;
  for (int j = 0; j < motion.jointCount(); ++j) {
    if (motion.skeleton().joint(j).isEndSite) continue;
    sum += motion.localRotation(a, j).angularDistance(motion.localRotation(b, j));
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

std::vector<Anomaly> detectAnomalies(const Motion& motion) {
  std::vector<Anomaly> anomalies;
  const int frames = motion.frameCount();
  if (frames < 3) return anomalies;
  const int offset = motion.source().fileFrameOffset;

  // A synthetic T-pose frame 0: a pose jump between frames 0 and 1 far above the typical
  // frame-to-frame change, while the rest of the take is smooth.
  std::vector<double> changes;
  const int probe = std::min(frames - 1, 200);
  for (int f = 1; f < probe; ++f) changes.push_back(meanRotationChange(motion, f, f + 1));
  const double typical = std::max(median(changes), 1e-4);
  const double first = meanRotationChange(motion, 0, 1);
  constexpr double kMinTPoseJumpRad = 5.0 * 3.14159265358979 / 180.0;
  if (first > kMinTPoseJumpRad && first > 10.0 * typical) {
    std::ostringstream msg;
    msg << "frame " << offset << " looks like a synthetic T-pose (mean joint rotation jumps "
        << first * 57.2957795 << " deg to the next frame; typical " << typical * 57.2957795
        << " deg): skip it with --skip-frames";
    anomalies.push_back({Anomaly::Kind::TPoseFrame, offset, msg.str()});
  }

  // Root teleports: a root step implying a speed no human reaches (> 15 m/s).
  constexpr double kMaxHumanSpeedMps = 15.0;
  const double maxStepM = kMaxHumanSpeedMps * motion.frameTimeS();
  for (int f = 0; f + 1 < frames; ++f) {
    const double stepM = (motion.rootTranslationM(f + 1) - motion.rootTranslationM(f)).norm();
    if (stepM > maxStepM) {
      std::ostringstream msg;
      msg << "root teleports " << stepM << " m between frames " << offset + f << " and "
          << offset + f + 1 << " (" << stepM / motion.frameTimeS() << " m/s)";
      anomalies.push_back({Anomaly::Kind::RootTeleport, offset + f + 1, msg.str()});
    }
  }
  return anomalies;
}

int suggestedSkipFrames(const std::vector<Anomaly>& anomalies) {
  // Only leading anomalies (in the first 10 frames) can be skipped away; later ones are
  // reported for the analyst to judge.
  constexpr int kLeadingFrames = 10;
  int skip = 0;
  for (const Anomaly& a : anomalies) {
    if (a.frame >= kLeadingFrames) continue;
    skip = std::max(skip, a.kind == Anomaly::Kind::TPoseFrame ? a.frame + 1 : a.frame);
  }
  return skip;
}

std::string anomalySummary(const Anomaly& anomaly) {
  if (anomaly.kind == Anomaly::Kind::TPoseFrame)
    return "synthetic T-pose at frame " + std::to_string(anomaly.frame);
  return "root teleport from frame " + std::to_string(anomaly.frame - 1) + " to " +
         std::to_string(anomaly.frame);
}

}  // namespace stepgraph
