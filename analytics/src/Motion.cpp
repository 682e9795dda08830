#include "stepgraph/analytics/Motion.h"

#include <stdexcept>

namespace stepgraph {

Motion::Motion(Skeleton skeleton, double frameTimeS, int frameCount)
    : skeleton_(std::move(skeleton)), frameTimeS_(frameTimeS), frameCount_(frameCount) {
  const size_t n = static_cast<size_t>(frameCount_) * static_cast<size_t>(skeleton_.jointCount());
  translations_.resize(n);
  rotations_.assign(n, Eigen::Quaterniond::Identity());
  for (int f = 0; f < frameCount_; ++f) {
    for (int j = 0; j < skeleton_.jointCount(); ++j) {
      translations_[index(f, j)] = skeleton_.joint(j).restOffsetM;
    }
  }
  source_.fileFrameCount = frameCount;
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
  const size_t j = static_cast<size_t>(skeleton_.jointCount());
  const auto begin = static_cast<std::ptrdiff_t>(static_cast<size_t>(first) * j);
  const auto end = static_cast<std::ptrdiff_t>(static_cast<size_t>(last + 1) * j);
  translations_ =
      std::vector<Eigen::Vector3d>(translations_.begin() + begin, translations_.begin() + end);
  rotations_ =
      std::vector<Eigen::Quaterniond>(rotations_.begin() + begin, rotations_.begin() + end);
  frameCount_ = last - first + 1;
}

void Motion::appendFrameFrom(const Motion& other, int frame) {
  if (other.jointCount() != jointCount()) {
    throw std::invalid_argument("appendFrameFrom: joint counts differ");
  }
  for (int j = 0; j < jointCount(); ++j) {
    translations_.push_back(other.localTranslationM(frame, j));
    rotations_.push_back(other.localRotation(frame, j));
  }
  ++frameCount_;
}

}  // namespace stepgraph
