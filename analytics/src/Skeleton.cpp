#include "stepgraph/analytics/Skeleton.h"

#include <array>
#include <stdexcept>

namespace stepgraph {

namespace {
constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};
}

std::string_view channelName(Channel channel) {
  return kChannelNames[static_cast<size_t>(channel)];
}

std::optional<Channel> channelFromName(std::string_view name) {
  // Any case: producers write Xposition, XPOSITION and ZPosition alike.
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (size_t i = 0; i < kChannelNames.size(); ++i) {
    const std::string_view known = kChannelNames[i];
    if (known.size() != name.size()) continue;
    bool same = true;
    for (size_t k = 0; k < known.size() && same; ++k) same = lower(known[k]) == lower(name[k]);
    if (same) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

int Skeleton::addJoint(Joint joint) {
  if (joint.parent >= static_cast<int>(joints_.size()) || (joint.parent < 0 && !joints_.empty())) {
    throw std::invalid_argument("Skeleton::addJoint: joint '" + joint.name +
                                "' must have an existing parent (only the first joint is a root)");
  }
  joints_.push_back(std::move(joint));
  return static_cast<int>(joints_.size()) - 1;
}

int Skeleton::find(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> Skeleton::children(int index) const {
  std::vector<int> result;
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].parent == index) result.push_back(static_cast<int>(i));
  }
  return result;
}

int Skeleton::channelCount() const {
  int count = 0;
  for (const Joint& joint : joints_) count += static_cast<int>(joint.channels.size());
  return count;
}

}  // namespace stepgraph
