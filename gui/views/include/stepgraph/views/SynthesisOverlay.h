#pragma once
// A synthesised velocity profile to draw over a transition graph, read from the synthesis
// report JSON (schema "stepgraph.synthesis/1", written by `stepgraph synth`).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph::views {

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
bool overlayMatches(const SynthesisOverlay& overlay, const std::string& origin,
                    const std::string& target);

/// Thrown for a report that cannot be read; what() is "file: message" (or "file:line: ...").
class OverlayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a report. Steps missing achieved_mps / wanted_mps / linear_mps simply leave that
/// profile shorter; a report with no usable step is an error.
SynthesisOverlay synthesisOverlayFromJson(std::string_view text, const std::string& displayName);
SynthesisOverlay readSynthesisOverlay(const std::filesystem::path& path);

}  // namespace stepgraph::views
