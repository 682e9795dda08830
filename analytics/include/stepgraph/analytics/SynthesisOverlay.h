#pragma once
// A synthesised velocity profile to draw over a transition graph: what the charts need of a
// synthesis report (schema "stepgraph.synthesis/1", written by `stepgraph synth`). A plain
// struct, so that io reads it (io/SynthesisReportReader.h, strictly, like its other readers)
// and the views draw it without reading any file format.

#include <string>
#include <vector>

namespace stepgraph {

/// Speeds per aligned step (x = aligned step index, key = 0).
struct SpeedProfile {
  std::string label;
  std::vector<double> alignedStep;
  std::vector<double> speedMps;
  bool empty() const { return alignedStep.empty(); }
};

struct SynthesisOverlay {
  std::string origin, target;
  SpeedProfile achieved;    ///< the synthesised motion's measured step velocities
  SpeedProfile requested;   ///< what synthesis asked for (the scaled mean graph)
  SpeedProfile linear;      ///< the linear baseline between the two end velocities
  std::string description;  ///< one line: "walk 1.30 m/s > run 3.80 m/s, lambda 1.12"
};

/// True when the overlay is of the graph's transition (or does not name one).
inline bool overlayMatches(const SynthesisOverlay& overlay, const std::string& origin,
                           const std::string& target) {
  if (overlay.origin.empty() && overlay.target.empty()) return true;
  return overlay.origin == origin && overlay.target == target;
}

}  // namespace stepgraph
