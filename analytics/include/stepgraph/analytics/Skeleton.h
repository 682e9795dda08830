#pragma once
// The skeleton: a joint hierarchy with rest offsets and the channel layout each joint had in
// its source file. Joints are stored parents-first, so one forward pass computes world poses.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph {

/// One animated degree of freedom, as BVH names them.
enum class Channel : unsigned char {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

std::string_view channelName(Channel channel);
/// The channel a BVH name stands for, in any case ("Xposition", "XPOSITION", "ZPosition").
std::optional<Channel> channelFromName(std::string_view name);
inline bool isRotation(Channel c) {
  return c >= Channel::Xrotation;
}

struct Joint {
  std::string name;
  int parent = -1;  ///< index of the parent joint, -1 for the root
  Eigen::Vector3d restOffsetM = Eigen::Vector3d::Zero();  ///< offset from the parent, parent frame
  std::vector<Channel> channels;  ///< as in the source file; empty for end sites
  bool isEndSite = false;
};

class Skeleton {
 public:
  /// Appends a joint; its parent must already be present (parents-first order).
  int addJoint(Joint joint);

  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int index) const { return joints_[static_cast<size_t>(index)]; }
  Joint& joint(int index) { return joints_[static_cast<size_t>(index)]; }
  int jointCount() const { return static_cast<int>(joints_.size()); }

  /// Exact name match, -1 when absent.
  int find(std::string_view name) const;
  /// Indices of the direct children of `index`.
  std::vector<int> children(int index) const;
  /// Total number of animated channels (sum over joints).
  int channelCount() const;

 private:
  std::vector<Joint> joints_;
};

}  // namespace stepgraph
