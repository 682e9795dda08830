#pragma once
// The synthesis panel's read-out of a result: the request as validated, the step window and
// nearest take, per step the wanted and achieved velocity and the clips blended, the quality
// metrics, the quality of the motion as written, and every warning.

#include <QString>

#include "SynthesisRunner.h"

namespace stepgraph::studio {

QString synthesisSummaryHtml(const SynthesisOutcome& outcome);

/// Its part on the motion as written (SynthesisOutcome::quality): flights and their gravity,
/// heading, facing, seams, knees, foot lock, skating, ends, and every acceptance check
/// (SynthesisAcceptance.h) it misses; empty without a result.
QString writtenQualityHtml(const SynthesisOutcome& outcome);

}  // namespace stepgraph::studio
