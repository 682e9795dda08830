#pragma once
// Mirroring: swaps left and right by joint name and reflects across the sagittal plane.

#include <string>
#include <string_view>

#include "stepgraph/analytics/Motion.h"

namespace stepgraph {

/// Name of the opposite-side joint, or the name itself when it has no side.
/// Handles Left/Right (any case, as prefix, suffix or infix), L/R prefixes and suffixes with
/// a separator ("L_Foot", "Foot_L", "Foot.L", "l_foot"), and CMU's lowercase "l"/"r" prefixes
/// ("lfemur" <-> "rfemur") when the counterpart exists in `skeleton`.
std::string mirrorName(std::string_view name, const Skeleton& skeleton);

/// For each joint, the index of its mirror twin (itself when unpaired).
std::vector<int> mirrorMap(const Skeleton& skeleton);

/// Mirrored copy: reflects across the plane normal to `lateralAxis` (X for CMU and Bandai
/// data, whose actors face +Z or -Z) and swaps left/right joint tracks.
Motion mirror(const Motion& motion, Axis lateralAxis = Axis::X);

}  // namespace stepgraph
