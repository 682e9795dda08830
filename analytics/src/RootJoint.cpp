// The joint whose motion is "the root" for step velocities and support checks.

#include "stepgraph/analytics/Contacts.h"

namespace stepgraph {

int locomotionRootJoint(const Motion& motion, const std::vector<Eigen::Vector3d>& positions) {
  const int frames = motion.frameCount();
  const int joints = motion.jointCount();
  if (frames == 0 || joints == 0) return 0;
  auto range = [&](int joint) {
    Eigen::Vector3d lo = positions[static_cast<size_t>(joint)];
    Eigen::Vector3d hi = lo;
    for (int f = 1; f < frames; ++f) {
      const Eigen::Vector3d& p = positions[static_cast<size_t>(f) * static_cast<size_t>(joints) +
                                           static_cast<size_t>(joint)];
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return (hi - lo).maxCoeff();
  };
  // A root that never moves (Bandai's joint_Root at the origin) is a container: follow the
  // child that moves most until a joint moves by more than a millimetre.
  constexpr double kStaticM = 1e-3;
  int joint = 0;
  while (frames > 1 && range(joint) < kStaticM) {
    const std::vector<int> children = motion.skeleton().children(joint);
    if (children.empty()) break;
    int best = children.front();
    double bestRange = range(best);
    for (const int c : children) {
      const double r = range(c);
      if (r > bestRange) {
        best = c;
        bestRange = r;
      }
    }
    joint = best;
  }
  return joint;
}

}  // namespace stepgraph
