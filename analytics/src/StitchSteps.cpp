#include "stepgraph/analytics/StitchSteps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stepgraph {

namespace {

// Where a segment's local ground frame sits in the world.
struct Placement {
  Eigen::Quaterniond yaw = Eigen::Quaterniond::Identity();
  Eigen::Vector3d offsetM = Eigen::Vector3d::Zero();  // horizontal position + support level
};

// Copies segment frame `local` (step-local frame index, may be < 0 or > frames) into `out`
// frame `f`, placed in the world.
void placeFrame(const StepSegment& seg, int local, const Placement& place, Motion& out, int f) {
  const int sf = std::clamp(seg.frame(local), 0, seg.motion.frameCount() - 1);
  for (int j = 0; j < out.jointCount(); ++j) {
    out.localRotation(f, j) = seg.motion.localRotation(sf, j);
    out.localTranslationM(f, j) = seg.motion.localTranslationM(sf, j);
  }
  out.localTranslationM(f, 0) = place.yaw * seg.motion.localTranslationM(sf, 0) + place.offsetM;
  out.localRotation(f, 0) = place.yaw * seg.motion.localRotation(sf, 0);
}

// Kovar's blend weight of the incoming motion: smooth (C1) from 0 to 1 over the window.
double incomingWeight(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * (3.0 - 2.0 * tau);
}

}  // namespace

int seamHalfWindowFrames(double blendWindowS, double frameTimeS) {
  if (!(blendWindowS > 0.0) || !(frameTimeS > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::lround(0.5 * blendWindowS / frameTimeS)));
}

StitchedMotion stitchSteps(const std::vector<StepSegment>& segments, const std::vector<int>& pelvis,
                           const StitchOptions& options) {
  if (segments.empty()) throw std::invalid_argument("stitchSteps: no steps");
  const Motion& first = segments.front().motion;
  const GroundAxes axes(first.upAxis());
  const double dt = first.frameTimeS();
  const size_t n = segments.size();

  StitchedMotion out;
  out.stepStartFrames.resize(n + 1);
  out.stepStartFrames[0] = 0;
  for (size_t k = 0; k < n; ++k) {
    if (segments[k].motion.jointCount() != first.jointCount()) {
      throw std::invalid_argument("stitchSteps: steps have different skeletons");
    }
    out.stepStartFrames[k + 1] = out.stepStartFrames[k] + segments[k].frames;
  }
  const int total = out.stepStartFrames[n] + 1;

  // Placements: step k+1 starts where step k ends, facing where step k faces at its end.
  std::vector<Placement> place(n);
  std::vector<double> level(n, 0.0);
  for (size_t k = 0; k + 1 < n; ++k) {
    const StepSegment& seg = segments[k];
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    chainPose(seg.motion, seg.frame(seg.frames), pelvis, p, q);
    const Eigen::Vector3d world = place[k].yaw * p + place[k].offsetM;
    level[k + 1] = level[k] + seg.riseM;
    place[k + 1].yaw = yawRotation(headingRad(place[k].yaw * q, axes), axes);
    place[k + 1].offsetM = world;
    place[k + 1].offsetM[axes.up] = level[k + 1];
  }

  // Half windows per seam, limited by the neighbours' extensions and lengths.
  const int wanted = seamHalfWindowFrames(options.blendWindowS, dt);
  out.seamHalfWindows.assign(n > 0 ? n - 1 : 0, 0);
  for (size_t k = 0; k + 1 < n; ++k) {
    int h = wanted;
    h = std::min({h, segments[k].post, segments[k + 1].pre, segments[k].frames / 3,
                  segments[k + 1].frames / 3});
    out.seamHalfWindows[k] = std::max(0, h);
    out.seamFrames.push_back(out.stepStartFrames[k + 1]);
  }

  out.motion = Motion(first.skeleton(), dt, total);
  out.motion.setUpAxis(first.upAxis());
  out.motion.source().format = "synthetic";
  out.leftContact.assign(static_cast<size_t>(total), 0);
  out.rightContact.assign(static_cast<size_t>(total), 0);
  out.supportLevelM.assign(static_cast<size_t>(total), 0.0);
  out.groundLevelM.assign(static_cast<size_t>(total), 0.0);
  Motion incoming(first.skeleton(), dt, 1);

  size_t k = 0;
  for (int f = 0; f < total; ++f) {
    while (k + 1 < n && f >= out.stepStartFrames[k + 1]) ++k;
    const StepSegment& seg = segments[k];
    const int local = f - out.stepStartFrames[k];
    placeFrame(seg, local, place[k], out.motion, f);
    auto copyContacts = [&](const StepSegment& s, int l) {
      const size_t sf = static_cast<size_t>(std::clamp(s.frame(l), 0, s.motion.frameCount() - 1));
      out.leftContact[static_cast<size_t>(f)] = s.leftContact[sf];
      out.rightContact[static_cast<size_t>(f)] = s.rightContact[sf];
    };
    copyContacts(seg, local);
    out.supportLevelM[static_cast<size_t>(f)] = level[k];
    // The level after step k (for the last step: where its final strike lands) and before it
    // (for the first step: where its trailing foot stands, one stair back on regular stairs).
    const double after = k + 1 < n ? level[k + 1] : level[k] + seg.riseM;
    const double before = k > 0 ? level[k - 1] : level[k] - seg.riseM;
    out.groundLevelM[static_cast<size_t>(f)] = std::min({level[k], after, before});

    // Inside a seam window: blend the step that ends here (continued past its end) with the
    // step that starts here (started early). Both are real motion from their source takes.
    int prevStep = -1, nextStep = -1, seam = -1;
    if (k + 1 < n && out.stepStartFrames[k + 1] - f <= out.seamHalfWindows[k]) {
      prevStep = static_cast<int>(k);
      nextStep = static_cast<int>(k + 1);
      seam = static_cast<int>(k);
    } else if (k > 0 && f - out.stepStartFrames[k] < out.seamHalfWindows[k - 1]) {
      prevStep = static_cast<int>(k - 1);
      nextStep = static_cast<int>(k);
      seam = static_cast<int>(k - 1);
    }
    if (seam < 0 || out.seamHalfWindows[static_cast<size_t>(seam)] == 0) continue;
    const int h = out.seamHalfWindows[static_cast<size_t>(seam)];
    const int seamFrame = out.stepStartFrames[static_cast<size_t>(nextStep)];
    const double b = incomingWeight(static_cast<double>(f - (seamFrame - h)) / (2.0 * h));
    const StepSegment& a = segments[static_cast<size_t>(prevStep)];
    const StepSegment& c = segments[static_cast<size_t>(nextStep)];
    const int localA = f - out.stepStartFrames[static_cast<size_t>(prevStep)];
    const int localC = f - seamFrame;
    // `out` frame f holds the step k pose; put the other one in `incoming` and blend.
    Motion& m = out.motion;
    if (static_cast<int>(k) == prevStep) {
      placeFrame(c, localC, place[static_cast<size_t>(nextStep)], incoming, 0);
      for (int j = 0; j < m.jointCount(); ++j) {
        m.localRotation(f, j) =
            interpolateRotation(m.localRotation(f, j), incoming.localRotation(0, j), b);
        m.localTranslationM(f, j) =
            (1.0 - b) * m.localTranslationM(f, j) + b * incoming.localTranslationM(0, j);
      }
    } else {
      placeFrame(a, localA, place[static_cast<size_t>(prevStep)], incoming, 0);
      for (int j = 0; j < m.jointCount(); ++j) {
        m.localRotation(f, j) =
            interpolateRotation(incoming.localRotation(0, j), m.localRotation(f, j), b);
        m.localTranslationM(f, j) =
            (1.0 - b) * incoming.localTranslationM(0, j) + b * m.localTranslationM(f, j);
      }
    }
    copyContacts(b < 0.5 ? a : c, b < 0.5 ? localA : localC);
    out.supportLevelM[static_cast<size_t>(f)] =
        (1.0 - b) * level[static_cast<size_t>(prevStep)] + b * level[static_cast<size_t>(nextStep)];
  }
  return out;
}

void holdAtEnds(StitchedMotion& stitched, int leadFrames, int tailFrames) {
  leadFrames = std::max(0, leadFrames);
  tailFrames = std::max(0, tailFrames);
  const Motion& in = stitched.motion;
  if ((leadFrames == 0 && tailFrames == 0) || in.frameCount() == 0) return;
  Motion out(in.skeleton(), in.frameTimeS(), 0);
  out.setUpAxis(in.upAxis());
  out.source() = in.source();
  for (int f = 0; f < leadFrames; ++f) out.appendFrameFrom(in, 0);
  for (int f = 0; f < in.frameCount(); ++f) out.appendFrameFrom(in, f);
  for (int f = 0; f < tailFrames; ++f) out.appendFrameFrom(in, in.frameCount() - 1);
  out.source().fileFrameCount = out.frameCount();
  stitched.motion = std::move(out);
  auto pad = [leadFrames, tailFrames](auto& track, auto lead, auto tail) {
    if (track.empty()) return;
    track.insert(track.begin(), static_cast<size_t>(leadFrames), lead);
    track.insert(track.end(), static_cast<size_t>(tailFrames), tail);
  };
  // Standing: both feet planted.
  pad(stitched.leftContact, static_cast<unsigned char>(1), static_cast<unsigned char>(1));
  pad(stitched.rightContact, static_cast<unsigned char>(1), static_cast<unsigned char>(1));
  if (!stitched.supportLevelM.empty())
    pad(stitched.supportLevelM, stitched.supportLevelM.front(), stitched.supportLevelM.back());
  if (!stitched.groundLevelM.empty())
    pad(stitched.groundLevelM, stitched.groundLevelM.front(), stitched.groundLevelM.back());
  for (int& f : stitched.stepStartFrames) f += leadFrames;
  for (int& f : stitched.seamFrames) f += leadFrames;
}

}  // namespace stepgraph
