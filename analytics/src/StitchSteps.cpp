#include "stepgraph/analytics/StitchSteps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stepgraph/analytics/OptionTable.h"

namespace stepgraph {

namespace {

// Where a piece's local ground frame sits in the world.
struct Placement {
  Eigen::Quaterniond yaw = Eigen::Quaterniond::Identity();
  Eigen::Vector3d offsetM = Eigen::Vector3d::Zero();  // horizontal position + support level
};

// A piece of the output: a step (its segment) or a hold (one still pose of a segment).
struct Piece {
  const StepSegment* segment = nullptr;
  int holdFrame = -1;  // >= 0: a hold of this segment frame (local index)
  int frames = 0;
  double riseM = 0.0;
  int segmentFrame(int local) const {
    const int f = holdFrame >= 0 ? segment->frame(holdFrame) : segment->frame(local);
    return std::clamp(f, 0, segment->motion.frameCount() - 1);
  }
  bool leftDown(int local) const {
    return holdFrame >= 0 || segment->leftContact[static_cast<size_t>(segmentFrame(local))];
  }
  bool rightDown(int local) const {
    return holdFrame >= 0 || segment->rightContact[static_cast<size_t>(segmentFrame(local))];
  }
};

// A pose as the offsets see it: per joint its local rotation and translation, the root placed
// in the world.
struct PoseAt {
  std::vector<Eigen::Quaterniond> rotation;
  std::vector<Eigen::Vector3d> translationM;
};

void placedPose(const Piece& piece, int local, const Placement& place, PoseAt& out) {
  const Motion& m = piece.segment->motion;
  const int sf = piece.segmentFrame(local);
  const int joints = m.jointCount();
  out.rotation.resize(static_cast<size_t>(joints));
  out.translationM.resize(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    out.rotation[static_cast<size_t>(j)] = m.localRotation(sf, j);
    out.translationM[static_cast<size_t>(j)] = m.localTranslationM(sf, j);
  }
  out.translationM[0] = place.yaw * m.localTranslationM(sf, 0) + place.offsetM;
  out.rotation[0] = place.yaw * m.localRotation(sf, 0);
}

// Rotation vector (axis times angle) of q, the short way round, and back.
Eigen::Vector3d logRotation(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond expRotation(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

// Half the critical damping of a spring whose offset halves in `halflifeS` (4 ln 2 / half-life).
double dampingOf(double halflifeS) {
  return 2.0 * 0.69314718055994531 / std::max(halflifeS, 1e-6);
}

// Offsets carried across seams: per joint a rotation (vector, left-multiplied in the parent's
// frame) and a translation, each with its velocity.
struct Offsets {
  std::vector<Eigen::Vector3d> rotation, rotationVelocity, translationM, translationVelocity;
  explicit Offsets(int joints)
      : rotation(static_cast<size_t>(joints), Eigen::Vector3d::Zero()),
        rotationVelocity(rotation),
        translationM(rotation),
        translationVelocity(rotation) {}
  // decayOffset for every component, with its exponential computed once.
  void decay(double halflifeS, double dtS) {
    const double y = dampingOf(halflifeS);
    const double e = std::exp(-y * dtS);
    const auto step = [&](std::vector<Eigen::Vector3d>& x, std::vector<Eigen::Vector3d>& v) {
      for (size_t j = 0; j < x.size(); ++j) {
        const Eigen::Vector3d j1 = v[j] + x[j] * y;
        x[j] = e * (x[j] + j1 * dtS);
        v[j] = e * (v[j] - j1 * (y * dtS));
      }
    };
    step(rotation, rotationVelocity);
    step(translationM, translationVelocity);
  }
  void apply(PoseAt& pose, const std::vector<bool>& moving) const {
    for (size_t j = 0; j < pose.rotation.size(); ++j) {
      pose.rotation[j] = (expRotation(rotation[j]) * pose.rotation[j]).normalized();
      if (moving[j]) pose.translationM[j] += translationM[j];
    }
  }
};

}  // namespace

void decayOffset(double& x, double& v, double halflifeS, double dtS) {
  const double y = dampingOf(halflifeS);
  const double j1 = v + x * y;
  const double e = std::exp(-y * dtS);
  x = e * (x + j1 * dtS);
  v = e * (v - j1 * y * dtS);
}

void validateStitchOptions(const StitchOptions& options) {
  // The range is the option table's (synthesis.seam_halflife_s).
  checkOptionRange(option("synthesis.seam_halflife_s"), options.halflifeS);
}

StitchedMotion stitchSteps(const std::vector<StepSegment>& segments, const std::vector<int>& pelvis,
                           const StitchOptions& options, int leadHoldFrames, int tailHoldFrames) {
  if (segments.empty()) throw std::invalid_argument("stitchSteps: no steps");
  validateStitchOptions(options);
  const Motion& first = segments.front().motion;
  const GroundAxes axes(first.upAxis());
  const double dt = first.frameTimeS();
  const int joints = first.jointCount();
  for (const StepSegment& s : segments) {
    if (s.motion.jointCount() != joints)
      throw std::invalid_argument("stitchSteps: steps have different skeletons");
    if (s.pre < 1 || s.post < 1)
      throw std::invalid_argument("stitchSteps: every step needs a frame of its take either side");
  }
  leadHoldFrames = std::max(0, leadHoldFrames);
  tailHoldFrames = std::max(0, tailHoldFrames);

  std::vector<Piece> pieces;
  if (leadHoldFrames > 0) pieces.push_back({&segments.front(), 0, leadHoldFrames, 0.0});
  for (const StepSegment& s : segments) pieces.push_back({&s, -1, s.frames, s.riseM});
  if (tailHoldFrames > 0)
    pieces.push_back({&segments.back(), segments.back().frames, tailHoldFrames, 0.0});
  const size_t n = pieces.size();
  const size_t firstStep = leadHoldFrames > 0 ? 1 : 0;

  StitchedMotion out;
  out.leadHoldFrames = leadHoldFrames;
  out.tailHoldFrames = tailHoldFrames;
  std::vector<int> start(n + 1, 0);
  for (size_t k = 0; k < n; ++k) start[k + 1] = start[k] + pieces[k].frames;
  const int total = start[n] + 1;
  for (size_t k = firstStep; k < firstStep + segments.size(); ++k)
    out.stepStartFrames.push_back(start[k]);
  out.stepStartFrames.push_back(start[firstStep + segments.size()]);
  for (size_t k = firstStep + 1; k < firstStep + segments.size(); ++k)
    out.seamFrames.push_back(start[k]);

  // Placements: piece k+1 starts where piece k ends (its root on the ground plane) and faces
  // the same way (every step's ground frame has its mean facing forward).
  std::vector<Placement> place(n);
  std::vector<double> level(n, 0.0);
  for (size_t k = 0; k + 1 < n; ++k) {
    Eigen::Vector3d endRoot, startRoot;
    Eigen::Quaterniond q;
    const Piece& a = pieces[k];
    const Piece& b = pieces[k + 1];
    chainPose(a.segment->motion, a.segmentFrame(a.frames), pelvis, endRoot, q);
    chainPose(b.segment->motion, b.segmentFrame(0), pelvis, startRoot, q);
    level[k + 1] = level[k] + a.riseM;
    place[k + 1].yaw =
        place[k].yaw * yawRotation(a.holdFrame >= 0 ? 0.0 : a.segment->turnRad, axes);
    place[k + 1].offsetM = place[k].yaw * endRoot + place[k].offsetM - place[k + 1].yaw * startRoot;
    place[k + 1].offsetM[axes.up] = level[k + 1];
  }

  out.motion = Motion(first.skeleton(), dt, total);
  out.motion.setUpAxis(first.upAxis());
  out.motion.source().format = "synthetic";
  out.plain = out.motion;
  out.leftContact.assign(static_cast<size_t>(total), 0);
  out.rightContact.assign(static_cast<size_t>(total), 0);
  out.supportLevelM.assign(static_cast<size_t>(total), 0.0);
  out.groundLevelM.assign(static_cast<size_t>(total), 0.0);

  // Joints whose translation moves: the root, and any joint with position channels.
  std::vector<bool> moving(static_cast<size_t>(joints), false);
  moving[0] = true;
  for (int j = 1; j < joints; ++j) {
    for (Channel c : first.skeleton().joint(j).channels)
      if (!isRotation(c)) moving[static_cast<size_t>(j)] = true;
  }

  Offsets offsets(joints);
  PoseAt pose, before, after, next, nextBefore, nextAfter;
  size_t k = 0;
  for (int f = 0; f < total; ++f) {
    if (f > 0) offsets.decay(options.halflifeS, dt);
    if (k + 1 < n && f >= start[k + 1]) {
      // A seam: the ending piece continued to this frame (with the offsets still decaying) is
      // what the output would have been; the difference to the new piece, and of their
      // velocities (central differences over their own real frames), becomes the offset.
      const Piece& a = pieces[k];
      const Piece& b = pieces[k + 1];
      const int la = f - start[k];
      placedPose(a, la, place[k], pose);
      placedPose(a, la - 1, place[k], before);
      placedPose(a, la + 1, place[k], after);
      placedPose(b, 0, place[k + 1], next);
      placedPose(b, -1, place[k + 1], nextBefore);
      placedPose(b, 1, place[k + 1], nextAfter);
      for (int j = 0; j < joints; ++j) {
        const size_t u = static_cast<size_t>(j);
        const Eigen::Quaterniond old = expRotation(offsets.rotation[u]) * pose.rotation[u];
        offsets.rotation[u] = logRotation(old * next.rotation[u].conjugate());
        const Eigen::Vector3d oldVelocity =
            offsets.rotationVelocity[u] +
            logRotation(after.rotation[u] * before.rotation[u].conjugate()) / (2.0 * dt);
        const Eigen::Vector3d newVelocity =
            logRotation(nextAfter.rotation[u] * nextBefore.rotation[u].conjugate()) / (2.0 * dt);
        offsets.rotationVelocity[u] = oldVelocity - newVelocity;
        if (!moving[u]) continue;
        offsets.translationM[u] += pose.translationM[u] - next.translationM[u];
        offsets.translationVelocity[u] +=
            (after.translationM[u] - before.translationM[u]) / (2.0 * dt) -
            (nextAfter.translationM[u] - nextBefore.translationM[u]) / (2.0 * dt);
      }
      ++k;
    }
    const Piece& piece = pieces[k];
    const int local = f - start[k];
    placedPose(piece, local, place[k], pose);
    for (int j = 0; j < joints; ++j) {
      out.plain.setLocalRotation(f, j, pose.rotation[static_cast<size_t>(j)]);
      out.plain.setLocalTranslationM(f, j, pose.translationM[static_cast<size_t>(j)]);
    }
    offsets.apply(pose, moving);
    for (int j = 0; j < joints; ++j) {
      out.motion.setLocalRotation(f, j, pose.rotation[static_cast<size_t>(j)]);
      out.motion.setLocalTranslationM(f, j, pose.translationM[static_cast<size_t>(j)]);
    }
    out.leftContact[static_cast<size_t>(f)] = piece.leftDown(local) ? 1 : 0;
    out.rightContact[static_cast<size_t>(f)] = piece.rightDown(local) ? 1 : 0;
    out.supportLevelM[static_cast<size_t>(f)] = level[k];
    // The level after this piece (for the last: where its final strike lands) and before it
    // (for the first: where its trailing foot stands, one stair back on regular stairs).
    const double afterLevel = k + 1 < n ? level[k + 1] : level[k] + piece.riseM;
    const double beforeLevel = k > 0 ? level[k - 1] : level[k] - piece.riseM;
    out.groundLevelM[static_cast<size_t>(f)] = std::min({level[k], afterLevel, beforeLevel});
  }
  return out;
}

}  // namespace stepgraph
