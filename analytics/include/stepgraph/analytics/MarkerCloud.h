#pragma once
// A marker take's markers at the frames of its analysed motion, for a view to draw: a marker
// take has no skeleton, so a lab user sees every marker as a point (MarkerMotion.h's marker
// skeleton is only the pelvis centre and the heel and toe points the analysis measures).
//
// Frame f of the cloud is the analysed (prepared: cropped, skipped, resampled, maybe mirrored)
// motion's frame f, showing the stored frame nearest its time (SourceFrames::toFile): markers
// are not interpolated, so a sample is drawn only where the lab measured it. Positions are in
// the model's axes (+Y up, the file's up axis turned as the motion was); a mirrored copy's
// markers are reflected across the same lateral axis and its left and right roles swapped, as
// mirror() swaps the marker skeleton's feet. Invalid samples (gaps, markers left at the origin)
// are flagged, never given a position to draw.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stepgraph/analytics/MarkerMotion.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/SourceFrames.h"

namespace stepgraph {

/// What a marker stands for in the analysis: the pelvis markers (the root), a foot's heel and
/// toe markers (its contacts), or nothing the analysis reads.
enum class MarkerRoleKind : unsigned char { Other, Pelvis, LeftFoot, RightFoot };

struct MarkerCloud {
  std::vector<std::string> names;     ///< per marker, without subject prefix ("LHEE")
  std::vector<MarkerRoleKind> roles;  ///< per marker
  /// Marker pairs drawn as links (markerLinks): the pelvis loop, thigh, shank and foot chains.
  std::vector<std::pair<int, int>> links;
  int frames = 0;
  std::vector<Eigen::Vector3d> positionsM;  ///< frame-major, model axes
  std::vector<unsigned char> valid;         ///< frame-major

  int markerCount() const { return static_cast<int>(names.size()); }
  const Eigen::Vector3d& position(int frame, int marker) const {
    return positionsM[at(frame, marker)];
  }
  bool isValid(int frame, int marker) const { return valid[at(frame, marker)] != 0; }
  /// Markers with a valid sample at `frame`.
  int validCount(int frame) const;

 private:
  size_t at(int frame, int marker) const {
    return static_cast<size_t>(frame) * names.size() + static_cast<size_t>(marker);
  }
};

/// The links between a take's markers: chains of the shipped sets' marker names (Plug-in Gait,
/// CMU, Qualisys, OpenSim, BTS: the pelvis loop, thigh, shank and foot) linked pairwise where
/// the take has both markers (names compared as MarkerTake::findPoint does). Indices are the
/// take's point indices.
std::vector<std::pair<int, int>> markerLinks(const MarkerTake& take);

/// The cloud of `source`'s take at the `frames.analysisFrameCount` analysis frames. Empty (no
/// markers) when the source holds no take. `mirroredAcross`: the lateral axis a mirrored copy
/// was reflected across (AnalysisOptions::mirrorLateralAxis); nullopt for the take itself.
MarkerCloud markerCloud(const MarkerSource& source, const SourceFrames& frames,
                        const UpDirection& fileUp, std::optional<Axis> mirroredAcross);

}  // namespace stepgraph
