#pragma once
// What `analyze` and `merge` do once a dataset's analysis is assembled: report the takes
// skipped, refuse to write when an annotation could not be applied, write the output set
// (when at least one transition was measured) and print the summary, so that a merged run
// ends exactly as a one-process run does.

#include <string>

#include "stepgraph/io/AnalysisOutputs.h"
#include "stepgraph/io/ProtectedInputs.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::cli {

struct AnalysisOutcome {
  const char* command = "analyze";  ///< for messages: "stepgraph COMMAND: ..."
  std::string input;                ///< the dataset, as given
  std::string out;                  ///< --out
  bool json = false;                ///< --json: the summary as JSON on stdout
  double seconds = 0.0;             ///< the run's time, for the JSON summary
};

/// Returns the exit code: 0 when the set was written, 1 when nothing was (no transition
/// measured, an annotation error, a write that failed).
int finishAnalysis(const AnalysisOutcome& how, pipeline::DatasetAnalysis& run,
                   const io::ReportContext& context, const io::ProtectedInputs& inputs);

}  // namespace stepgraph::cli
