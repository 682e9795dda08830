#pragma once
// The synthesis panel's read-out of a result: the request as validated, the step window and
// nearest take, per step the wanted and achieved velocity and the clips blended, the quality
// metrics and every warning.

#include <QString>

#include "SynthesisRunner.h"

namespace stepgraph::studio {

QString synthesisSummaryHtml(const SynthesisOutcome& outcome);

}  // namespace stepgraph::studio
