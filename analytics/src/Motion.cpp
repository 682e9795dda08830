#include "stepgraph/analytics/Motion.h"

#include <cstddef>
#include <stdexcept>

namespace stepgraph {

Motion::Motion(Skeleton skeleton, double frameTimeS, int frameCount)
    : skeleton_(std::move(skeleton)), frameTimeS_(frameTimeS) {
  const int joints = skeleton_.jointCount();
  std::vector<Eigen::Vector3d> rest(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) rest[static_cast<size_t>(j)] = skeleton_.joint(j).restOffsetM;
  const std::vector<Eigen::Quaterniond> identity(static_cast<size_t>(joints),
                                                 Eigen::Quaterniond::Identity());
  reserveFrames(frameCount);
  for (int f = 0; f < frameCount; ++f) appendFrame(rest.data(), identity.data());
  source_.fileFrameCount = frameCount;
}

void Motion::reserveFrames(int frames) {
  if (frames <= 0) return;
  const auto n = static_cast<size_t>(frames);
  const auto joints = static_cast<size_t>(skeleton_.jointCount());
  if (joints == 0) return;
  rootTranslations_.reserve(n);
  translations_.reserve(n * (joints - 1) * 3);
  rotations_.reserve(n * joints * 4);
}

void Motion::scaleTranslations(double factor) {
  for (Eigen::Vector3d& t : rootTranslations_) t *= factor;
  for (float& t : translations_) t = static_cast<float>(static_cast<double>(t) * factor);
}

void Motion::appendFrame(const Eigen::Vector3d* translations, const Eigen::Quaterniond* rotations) {
  const int joints = skeleton_.jointCount();
  ++frameCount_;
  if (joints == 0) return;
  rootTranslations_.push_back(translations[0]);
  // Grown by one frame (within the reserved room) and written once: the few bytes resize()
  // clears are in cache and overwritten at once.
  const size_t t0 = translations_.size();
  translations_.resize(t0 + 3 * static_cast<size_t>(joints - 1));
  float* t = translations_.data() + t0;
  for (int j = 1; j < joints; ++j, t += 3) {
    t[0] = static_cast<float>(translations[j].x());
    t[1] = static_cast<float>(translations[j].y());
    t[2] = static_cast<float>(translations[j].z());
  }
  const size_t r0 = rotations_.size();
  rotations_.resize(r0 + 4 * static_cast<size_t>(joints));
  float* r = rotations_.data() + r0;
  for (int j = 0; j < joints; ++j, r += 4) {
    const Eigen::Quaterniond& q = rotations[j];
    r[0] = static_cast<float>(q.x());
    r[1] = static_cast<float>(q.y());
    r[2] = static_cast<float>(q.z());
    r[3] = static_cast<float>(q.w());
  }
}

void Motion::dropLeadingFrames(int count) {
  if (count <= 0) return;
  if (count >= frameCount_) {
    throw std::invalid_argument("cannot skip " + std::to_string(count) + " frames of a " +
                                std::to_string(frameCount_) + "-frame motion");
  }
  cropFrames(count, frameCount_ - 1);
  source_.fileFrameOffset += count;
}

void Motion::cropFrames(int first, int last) {
  if (first < 0 || last >= frameCount_ || first > last) {
    throw std::invalid_argument("frame range " + std::to_string(first) + ".." +
                                std::to_string(last) + " outside 0.." +
                                std::to_string(frameCount_ - 1));
  }
  // In place: erase the tail, then the head (no second copy of a long motion).
  const auto keep = [first, last](auto& values, size_t perFrame) {
    using Diff = std::ptrdiff_t;
    values.erase(values.begin() + static_cast<Diff>(static_cast<size_t>(last + 1) * perFrame),
                 values.end());
    values.erase(values.begin(),
                 values.begin() + static_cast<Diff>(static_cast<size_t>(first) * perFrame));
    values.shrink_to_fit();
  };
  const auto joints = static_cast<size_t>(skeleton_.jointCount());
  keep(rootTranslations_, 1);
  keep(translations_, joints > 0 ? (joints - 1) * 3 : 0);
  keep(rotations_, joints * 4);
  frameCount_ = last - first + 1;
}

void Motion::appendFrameFrom(const Motion& other, int frame) {
  if (other.jointCount() != jointCount()) {
    throw std::invalid_argument("appendFrameFrom: joint counts differ");
  }
  const int joints = jointCount();
  if (joints == 0) {
    ++frameCount_;
    return;
  }
  rootTranslations_.push_back(other.rootTranslations_[static_cast<size_t>(frame)]);
  const auto t =
      other.translations_.begin() +
      static_cast<std::ptrdiff_t>(3 * static_cast<size_t>(frame) * static_cast<size_t>(joints - 1));
  translations_.insert(translations_.end(), t, t + 3 * (joints - 1));
  const auto r =
      other.rotations_.begin() +
      static_cast<std::ptrdiff_t>(4 * static_cast<size_t>(frame) * static_cast<size_t>(joints));
  rotations_.insert(rotations_.end(), r, r + 4 * joints);
  ++frameCount_;
}

}  // namespace stepgraph
