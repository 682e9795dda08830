#pragma once
// One take's contacts and steps, found as the analysis finds them and shown as the studio shows
// them: loaded through io::loadTake (leading anomaly frames skipped when no skip is given),
// prepared (resampled to the analysis frame rate, not mirrored) and detected with the take's
// per-take overrides and annotations. `stepgraph inspect --contacts` reports them in file
// frames, `stepgraph render skeleton` draws the prepared motion with them; both count frames
// as the studio's timeline does (analysis frames, 60 per second by default), through here.

#include <filesystem>

#include "stepgraph/analytics/Analysis.h"
#include "stepgraph/analytics/AnalysisInput.h"

namespace stepgraph::pipeline {

struct TakeContacts {
  TakeInput input;        ///< as loaded (file frames, anomalies, notes)
  Motion prepared;        ///< the motion analysis.steps index: resampled, not mirrored
  TakeAnalysis analysis;  ///< contacts, steps, sourceFrames (analysis <-> file frames)
};

/// The take a motion file given on its own stands for: the file as its path and id, its folder
/// as the participant; its id is the id of a per-take override of `options` whose id the path
/// ends with (../shared/mocap/cmu_asfamc/14/14_21.amc is take cmu_asfamc/14/14_21.amc), so that
/// a config's override applies as it does in the dataset.
TakeSource fileTakeSource(const std::filesystem::path& file, const AnalysisOptions& options);

/// Loads, prepares and analyses one take (its mirrored copy is not analysed). Throws
/// io::ParseError when the take cannot be loaded, std::invalid_argument when it cannot be
/// prepared; a take whose contacts cannot be found (feet not found, too short) comes back with
/// analysis.failed and analysis.error saying why, its prepared motion still there to be shown.
TakeContacts takeContacts(const TakeSource& source, const AnalysisOptions& options);

}  // namespace stepgraph::pipeline
