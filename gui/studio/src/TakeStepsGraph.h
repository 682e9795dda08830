#pragma once
// What the step bars draw for a session without a transition graph (lab captures of steady
// walking, takes opened on their own that no manifest labels with a transition): every
// analysed take's steps in take order, unaligned, so that an analyst validating the captures
// still compares the takes' step counts, speeds and edited steps, and clicks a step to seek.

#include <optional>

#include "Session.h"
#include "stepgraph/analytics/TransitionGraph.h"

namespace stepgraph::studio {

/// One row per analysed take and mirrored copy that has steps (failed takes and takes without
/// a step have none), every step kept, none the key (keyStepIndex -1), alignedIndex the step's
/// index in the take; no statistics (points). Draw it with StepBarsOptions::unaligned.
TransitionGraph takeStepsGraph(const Session& session);

/// The take a new session shows first when no transition is selected: the first original take
/// of the session tree's first participant that was analysed (the tree's order).
std::optional<TakeRef> firstShownTake(const Session& session);

}  // namespace stepgraph::studio
