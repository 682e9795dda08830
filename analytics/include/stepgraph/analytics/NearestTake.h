#pragma once
// The nearest real take of a synthesis, cut to the steps the synthesis follows, so that the
// two play the same part of the transition side by side: the take's steps inside the
// synthesis' aligned-step window (StepWindow), from the first one's strike to the last one's
// end. The whole take from its frame 0 would often be strides ahead or behind (127_04 stands
// for 2 s before it walks).

#include <memory>
#include <optional>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/TakeRef.h"

namespace stepgraph {

struct NearestTakeClip {
  TakeRef take;
  std::shared_ptr<const Motion> motion;  ///< the prepared motion, cropped to the window
  std::optional<FootContacts> contacts;  ///< cropped the same way
  int firstFrame = 0;                    ///< analysis frames of the prepared motion, inclusive
  int lastFrame = 0;
  bool cropped = false;  ///< false: the take's alignment was not found, the whole take
};

/// The clip of the synthesis' nearest take (result.window.nearestTake), given that take's
/// analysis and prepared motion (the motion its step frames index). nullopt when the
/// synthesis names no nearest take, or `analysis` is not that take, or there is no motion.
std::optional<NearestTakeClip> nearestTakeClip(const LookupTable& table,
                                               const SynthesisResult& result,
                                               const TakeAnalysis* analysis,
                                               std::shared_ptr<const Motion> prepared);

/// Contact flags (and support levels, intervals) of frames [first, last] only, renumbered
/// from 0.
FootContacts cropContacts(const FootContacts& contacts, int first, int last);

}  // namespace stepgraph
