#pragma once
// What a user asks the synthesis for, and its validation against the lookup table: each
// velocity must lie in its action's bounds [vmin, vmax] (the paper's guard against asking for a
// motion the data cannot support); the pair must have a graph.

#include <stdexcept>
#include <string>
#include <vector>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/SynthesisProfile.h"

namespace stepgraph {

struct SynthesisRequest {
  std::string origin, target;
  double vFromMps = 0.0;
  double vToMps = 0.0;
  ProfileKind profile = ProfileKind::Endpoint;
  bool clamp = false;  ///< clamp out-of-range velocities into the bounds (with a warning)
};

/// A request the table cannot serve. kind() lets front ends map errors to exit codes.
class SynthesisError : public std::runtime_error {
 public:
  enum class Kind {
    OutOfRange,     ///< a velocity outside its action's bounds (and clamping is off)
    UnknownAction,  ///< an action the table knows nothing about
    UnknownPair,    ///< both actions known, but no graph for the pair
    InvalidInput,   ///< non-finite or negative velocity, empty names
    NoClips,        ///< no step clip fits a planned step
    ClipSource,     ///< a source take could not be loaded (moved, unreadable)
  };
  SynthesisError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct ValidatedRequest {
  SynthesisRequest request;  ///< velocities clamped when clamping applied
  const TransitionGraph* graph = nullptr;
  std::vector<std::string> warnings;
};

/// "walk>run, run>walk (derived), ..." : the pairs the table holds, for error messages.
std::string describeTablePairs(const LookupTable& table);

/// Throws SynthesisError. An action without bounds in the table is accepted with a warning
/// (nothing to check against); an action without bounds and without any graph is unknown.
ValidatedRequest validateRequest(const LookupTable& table, const SynthesisRequest& request);

}  // namespace stepgraph
