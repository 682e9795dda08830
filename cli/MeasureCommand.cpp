// stepgraph measure: the quality of a written motion, measured on the file alone.
//   stepgraph measure FILE.bvh [--synthesis-report R.json] [--table DIR/lookup.json]
//                    [--json OUT.json]
// The report (of `stepgraph synth`) says where the seams and steps are and what was asked; its
// own numbers are not read. The table (optional) gives the step detector its analysis used.
// Exit codes: 0 measured, 1 an unreadable file, 2 a usage error.
#include <iostream>
#include <string>

#include "Commands.h"
#include "QualitySummary.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/SynthesisReport.h"
#include "stepgraph/pipeline/OutputSet.h"
#include "stepgraph/pipeline/WrittenQuality.h"

namespace stepgraph::cli {

namespace {

struct MeasureArgs {
  std::string motion, report, table, json;
};

int runMeasure(const MeasureArgs& args) {
  try {
    if (!args.json.empty()) {
      // The one list of what no output may replace: the motion's files (an .amc's .asf too),
      // the report and the table.
      pipeline::ProtectedInputs inputs;
      for (const std::filesystem::path& file : io::motionFiles(args.motion)) inputs.file(file);
      inputs.file(args.report).file(args.table);
      inputs.refuse({{"--json", args.json}});
    }
    QualityExpectations expectations;
    if (!args.report.empty()) {
      setCurrentFile(args.report);
      expectations = io::readSynthesisExpectations(args.report);
    }
    QualityOptions options;
    if (!args.table.empty()) {
      setCurrentFile(args.table);
      options.steps =
          pipeline::tableStepConfig(io::readLookupTable(io::lookupTableFile(args.table)));
    }
    setCurrentFile(args.motion);
    const MotionQuality quality = pipeline::measureMotionFile(args.motion, expectations, options);
    printQualitySummary(quality, expectations, args.motion, std::cout);
    if (!args.json.empty()) {
      io::writeFileAtomic(args.json,
                          io::motionQualityToJson(quality, expectations, args.motion) + "\n");
      std::cout << "wrote " << args.json << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "stepgraph measure: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void addMeasureCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<MeasureArgs>();
  auto* cmd = app.add_subcommand(
      "measure", "Measure a written motion: flights, heading, seams, knees, foot lock, ends");
  cmd->add_option("motion", args->motion, "Motion file (BVH, AMC)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--synthesis-report", args->report,
                  "The `stepgraph synth` report of the motion: where its seams and steps are and "
                  "what was asked (its measurements are not read)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--table", args->table,
                  "Lookup table whose analysis' step detector re-detects the contacts")
      ->check(CLI::ExistingPath);
  cmd->add_option("--json", args->json, "Also write the measurements as JSON");
  cmd->callback([args, &exitCode] { exitCode = runMeasure(*args); });
}

}  // namespace stepgraph::cli
