#include "RealTakes.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "stepgraph/analytics/Anomalies.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Resample.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::test {

Motion loadPreparedTake(const std::string& file) {
  Motion motion = io::loadMotion(mocapDir() / file);
  const int skip = suggestedSkipFrames(motion.source().anomalies);
  if (skip > 0) motion.dropLeadingFrames(skip);
  return resample(motion, kAnalysisFrameTimeS);
}

double alternationRatio(const std::vector<Step>& steps) {
  if (steps.empty()) return 0.0;
  const auto alternating =
      std::count_if(steps.begin(), steps.end(), [](const Step& s) { return s.endFoot != s.foot; });
  return static_cast<double>(alternating) / static_cast<double>(steps.size());
}

double autocorrelationCadence(const Motion& motion, int ankleJoint) {
  const std::vector<Eigen::Vector3d> positions = computeAllPositions(motion);
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  const int up = static_cast<int>(motion.upAxis());
  std::vector<double> h(static_cast<size_t>(frames));
  double mean = 0.0;
  for (int f = 0; f < frames; ++f) {
    h[static_cast<size_t>(f)] = positions[static_cast<size_t>(f) * static_cast<size_t>(joints) +
                                          static_cast<size_t>(ankleJoint)][up];
    mean += h[static_cast<size_t>(f)] / frames;
  }
  for (double& v : h) v -= mean;
  const double dt = motion.frameTimeS();
  const int minLag = static_cast<int>(0.4 / dt);
  const int maxLag = std::min(static_cast<int>(3.0 / dt), frames / 2);
  auto correlation = [&](int lag) {
    double sum = 0.0;
    for (int f = 0; f + lag < frames; ++f) {
      sum += h[static_cast<size_t>(f)] * h[static_cast<size_t>(f + lag)];
    }
    return sum / (frames - lag);
  };
  // The first local maximum that is clearly positive: the stride period.
  const double zero = correlation(0);
  for (int lag = minLag + 1; lag < maxLag; ++lag) {
    const double c = correlation(lag);
    if (c > 0.3 * zero && c >= correlation(lag - 1) && c >= correlation(lag + 1)) {
      return 2.0 / (lag * dt);
    }
  }
  return 0.0;
}

std::string takeSummary(const std::string& file, const TakeSteps& t) {
  std::map<std::string, int> classes;
  int flights = 0;
  double meanSpeed = 0.0;
  for (const Step& s : t.steps) {
    ++classes[actionClassName(s.actionClass)];
    flights += s.flight ? 1 : 0;
    meanSpeed += s.speedMps / static_cast<double>(t.steps.size());
  }
  double longestFlightS = 0.0;
  for (const FlightPhase& f : t.flights) longestFlightS = std::max(longestFlightS, f.durationS);
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << std::left << std::setw(62) << file << " steps "
      << std::setw(3) << t.steps.size() << " cadence " << t.cadenceStepsPerS << "/s alt "
      << alternationRatio(t.steps) << " flight " << flights << " (longest " << longestFlightS
      << " s) v " << meanSpeed << " m/s  classes";
  for (const auto& [name, count] : classes) out << " " << name << ":" << count;
  return out.str();
}

std::vector<ManifestTake> takesWithActions(const std::vector<std::string>& actions) {
  std::vector<ManifestTake> out;
  for (const ManifestTake& t : manifestTakes()) {
    if (std::find(actions.begin(), actions.end(), t.actions) != actions.end()) out.push_back(t);
  }
  return out;
}

}  // namespace stepgraph::test
