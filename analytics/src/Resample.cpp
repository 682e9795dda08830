#include "stepgraph/analytics/Resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stepgraph/analytics/Limits.h"

namespace stepgraph {

void sampleFrame(const Motion& motion, double timeS, Motion& out, int outFrame,
                 RotationBlend blend) {
  const int last = motion.frameCount() - 1;
  const double position =
      std::clamp(timeS / motion.frameTimeS(), 0.0, static_cast<double>(std::max(last, 0)));
  const int f0 = std::min(static_cast<int>(std::floor(position)), last);
  const int f1 = std::min(f0 + 1, last);
  const double alpha = position - f0;
  for (int j = 0; j < motion.jointCount(); ++j) {
    out.setLocalTranslationM(
        outFrame, j,
        (1.0 - alpha) * motion.localTranslationM(f0, j) + alpha * motion.localTranslationM(f1, j));
    const Eigen::Quaterniond q0 = motion.localRotation(f0, j);
    const Eigen::Quaterniond q1 = motion.localRotation(f1, j);
    // Both take the short way round (Eigen's slerp flips the sign of a negative dot product).
    if (alpha == 0.0) {
      out.setLocalRotation(outFrame, j, q0);
    } else {
      out.setLocalRotation(
          outFrame, j,
          blend == RotationBlend::Slerp ? q0.slerp(alpha, q1) : interpolateRotation(q0, q1, alpha));
    }
  }
}

Motion resample(const Motion& motion, double targetFrameTimeS) {
  if (!(targetFrameTimeS > 0.0)) throw std::invalid_argument("resample: frame time must be > 0");
  if (motion.frameCount() == 0) return motion;
  // Keep the whole duration: the last output frame lands on or just before the last input.
  // Counted in double and checked against the limits before anything is allocated: a short
  // file with a huge frame time (or a tiny target) would otherwise ask for gigabytes.
  const double wanted = std::floor(motion.durationS() / targetFrameTimeS + 1e-9) + 1.0;
  const std::string_view exceeded = exceededMotionLimit(wanted, motion.jointCount());
  if (!exceeded.empty()) {
    throw LimitError(std::string(exceeded), "resampling " + std::to_string(motion.frameCount()) +
                                                " frames (" + std::to_string(motion.durationS()) +
                                                " s) to " + std::to_string(targetFrameTimeS) +
                                                " s per frame would make " +
                                                motionSizeText(wanted, motion.jointCount()));
  }
  const int frames = static_cast<int>(wanted);
  Motion out(motion.skeleton(), targetFrameTimeS, frames);
  for (int f = 0; f < frames; ++f) sampleFrame(motion, f * targetFrameTimeS, out, f);
  out.source() = motion.source();
  out.setUpAxis(motion.upAxis());
  return out;
}

}  // namespace stepgraph
