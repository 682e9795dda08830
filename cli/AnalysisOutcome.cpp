// The end of an analysis, shared by `analyze` and `merge` (AnalysisOutcome.h).
#include "AnalysisOutcome.h"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "AnnotationsOption.h"
#include "stepgraph/frontend/FrontEnd.h"
#include "stepgraph/io/AnnotationsSummary.h"
#include "stepgraph/pipeline/OutputSet.h"

namespace stepgraph::cli {

int finishAnalysis(const AnalysisOutcome& how, pipeline::DatasetAnalysis& run,
                   const io::ReportContext& context, const io::ProtectedInputs& inputs) {
  const pipeline::DatasetLoad& data = run.load;
  AnalysisResult& result = run.result;
  for (const io::LoadFailure& f : data.failures) {
    std::cerr << "stepgraph " << how.command << ": skipped: " << f.text() << "\n";
  }
  for (const std::string& w : result.warnings) {
    std::cerr << "stepgraph " << how.command << ": skipped: " << w << "\n";
  }
  if (!result.annotationErrors.empty())
    return reportAnnotationErrors(how.command, result.annotations, result.annotationErrors);
  // A run that measured nothing (a typo in the manifest, a dataset not mounted) writes nothing:
  // the previous good set stays for synth, instead of an empty one in its place.
  const bool written = result.transitionsAnalysed > 0;
  if (written) {
    setCurrentFile(how.out);
    try {
      // No output of the set may replace an input (a take named report.md, --out on the data).
      pipeline::writeAnalysisOutputs(how.out, run, context, inputs.list());
    } catch (const std::exception& e) {
      std::cerr << "stepgraph " << how.command << ": cannot write the outputs: " << e.what()
                << "\n";
      return 1;
    }
  }
  int measured = 0, derived = 0, analysed = 0, failed = 0;
  for (const auto& kv : result.table.graphs) (kv.second.derived ? derived : measured)++;
  // A take and its mirrored copy are one capture: the report and the studio count captures,
  // and so does the summary line (the JSON keeps both counts).
  int capturesAnalysed = 0, capturesFailed = 0;
  for (const TakeAnalysis& t : result.takes) {
    (t.failed ? failed : analysed)++;
    if (!t.take.mirrored) (t.failed ? capturesFailed : capturesAnalysed)++;
  }
  const int copiesAnalysed = analysed - capturesAnalysed;
  if (how.json) {
    nlohmann::ordered_json j;
    j["input"] = how.input;
    j["out"] = how.out;
    j["takes_loaded"] = run.loadedTakes;
    j["takes_analysed"] = analysed;             // copies included
    j["captures_analysed"] = capturesAnalysed;  // copies not counted
    j["captures_failed"] = capturesFailed;
    j["load_failures"] = nlohmann::json::array();
    for (const io::LoadFailure& f : data.failures) j["load_failures"].push_back(f.text());
    j["analysis_failures"] = result.warnings;
    j["transitions_analysed"] = result.transitionsAnalysed;
    j["graphs"] = nlohmann::json::array();
    for (const auto& kv : result.table.graphs) {
      j["graphs"].push_back({{"origin", kv.second.origin},
                             {"target", kv.second.target},
                             {"extreme", keyExtremeName(kv.second.extreme)},
                             {"derived", kv.second.derived},
                             {"derived_from_rest", derivedFromRest(kv.second)},
                             {"takes", kv.second.takes.size()},
                             {"steps_before", kv.second.stepsBefore},
                             {"steps_after", kv.second.stepsAfter}});
    }
    j["rest_aliases"] = nlohmann::json::object();
    for (const auto& [pair, servedBy] : result.table.restAliases) {
      j["rest_aliases"][pair.first + ">" + pair.second] = servedBy.first + ">" + servedBy.second;
    }
    j["bounds"] = nlohmann::json::object();
    for (const auto& kv : result.table.bounds) {
      j["bounds"][kv.first] = {kv.second.minMps, kv.second.maxMps};
    }
    j["clips"] = result.table.clips.size();
    if (result.annotations.active()) j["annotations"] = io::annotationsSummaryJson(result);
    j["seconds"] = how.seconds;
    j["outputs"] = written ? nlohmann::ordered_json{"lookup.json", "steps.csv", "graphs.csv",
                                                    "gait.csv",    "report.md", "clips.bin"}
                           : nlohmann::ordered_json::array();
    std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  } else {
    std::cout << "analysed " << capturesAnalysed << " takes";
    if (copiesAnalysed > 0) std::cout << " and their " << copiesAnalysed << " mirrored copies";
    std::cout << " (" << capturesFailed << " failed, " << data.failures.size()
              << " not loaded): " << result.transitionsAnalysed
              << " take transitions measured (copies included), " << measured
              << " measured graphs, " << derived << " derived"
              << (result.table.restAliases.empty()
                      ? std::string()
                      : ", " + std::to_string(result.table.restAliases.size()) +
                            " served under the other rest label")
              << "; "
              << (written ? "wrote " + how.out +
                                "/{lookup.json,steps.csv,graphs.csv,gait.csv,report.md,"
                                "clips.bin}"
                          : std::string("nothing written"))
              << "\n";
    if (result.annotations.active()) {
      std::cout << "annotations " << io::annotationsSummaryLine(result) << " (report.md, "
                << "\"Annotations applied\")\n";
    }
  }
  if (!written) {
    std::cerr << "stepgraph " << how.command
              << ": no transition was analysed (takes need at least two phases, "
                 "e.g. actions walk>run); nothing written"
              << (std::filesystem::exists(how.out) ? ", " + how.out + " left as it was" : "")
              << "\n";
    return 1;
  }
  return 0;
}

}  // namespace stepgraph::cli
