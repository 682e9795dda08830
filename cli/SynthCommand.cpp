// stepgraph synth: a transition from a lookup table to a BVH file (and a JSON report).
//   stepgraph synth --table DIR/lookup.json --from walk --to run --v-from 1.3 --v-to 3.8
//                   --out walk_run.bvh [--report walk_run.json] [--profile endpoint|literal|linear]
//                   [--clamp]
// Exit codes: 0 success, 1 validation or data error (out-of-range velocity, unknown pair,
// unreadable table, moved source take), 2 usage error.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "Commands.h"
#include "QualitySummary.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisOptionTable.h"
#include "stepgraph/analytics/SynthesisSteps.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/Memory.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ProtectedInputs.h"
#include "stepgraph/io/SynthesisReport.h"
#include "stepgraph/pipeline/ClipDatabase.h"
#include "stepgraph/pipeline/OutputSet.h"
#include "stepgraph/pipeline/WrittenQuality.h"

namespace stepgraph::cli {

namespace {

struct SynthArgs {
  std::string table, origin, target, out, report, skeleton;
  double vFromMps = 0.0, vToMps = 0.0;
  /// The option table's synthesis rows (--profile, --clamp, --seam-halflife, --time-scale,
  /// --stride-scale, --no-foot-lock), at their defaults until a flag sets them.
  SynthesisSettings settings;
  bool quiet = false;
};

void printSummary(const SynthesisResult& r, std::ostream& out) {
  char line[1024];
  std::snprintf(line, sizeof line,
                "%s>%s, profile %s, asked %.3f -> %.3f m/s, lambda %.4f: %zu steps, "
                "%d frames (%.2f s) on the skeleton of %s%s\n",
                r.origin.c_str(), r.target.c_str(), profileKindName(r.request.profile),
                r.request.vFromMps, r.request.vToMps, r.profile.lambda, r.steps.size(),
                r.motion.frameCount(), r.motion.durationS(), r.referenceTake.id.c_str(),
                r.referenceTake.mirrored ? " (mirrored)" : "");
  out << line;
  if (r.leadHoldFrames > 0 || r.tailHoldFrames > 0) {
    std::snprintf(line, sizeof line,
                  "  standing still: %.2f s before the first step, %.2f s after the last\n",
                  r.leadHoldFrames * r.frameTimeS, r.tailHoldFrames * r.frameTimeS);
    out << line;
  }
  out << "  step aligned action    rest foot   wanted  reach  time stride flight  clips\n";
  for (const SynthesizedStep& s : r.steps) {
    std::string clips;
    for (const SynthesizedClip& c : s.clips) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s[%d-%d] w=%.2f", clips.empty() ? "" : " + ",
                    c.take.name().c_str(), c.startFrame, c.endFrame, c.weight);
      clips += buf;
    }
    std::snprintf(line, sizeof line, "  %4d %7d %-9s %-4s %-5s %7.3f %6.3f %5.2f %6.2f %5.2fs  ",
                  s.plan.step, s.plan.alignedStep, s.plan.action.c_str(), restKindName(s.plan.rest),
                  footName(s.plan.foot), s.plan.wantedMps, s.reachMps, s.timeScale, s.speedScale,
                  s.flightS);
    out << line << clips << "\n";
  }
  std::snprintf(line, sizeof line,
                "  foot lock: %d of %d locked frames unreached; skating before it %.2f / %.2f cm "
                "(mean / max per contact)\n",
                r.footLock.unreachedFrames, r.footLock.lockedFrames, r.meanSlideBeforeIkCm,
                r.maxSlideBeforeIkCm);
  out << line;
}

int runSynth(const SynthArgs& input) {
  // The table, its tree and the decoded takes of the shared corpus' synthesis take about 6
  // MiB of heap (Memory.h): taken in one call instead of a fault per page.
  io::populateHeap(std::size_t{8} << 20);
  SynthArgs args = input;
  LookupTable table;
  std::filesystem::path setFolder;  // the table's own set: its clips.bin is read from there
  setCurrentFile(args.table);
  try {
    args.table = io::lookupTableFile(args.table).string();
    table = io::readLookupTable(args.table, &setFolder);
    // Neither output may replace the table, its clip database, a take it names (by its path or,
    // for a table moved away from its data, by the identity recorded), or the other output.
    io::ProtectedInputs inputs;
    inputs.addTable(args.table, table, setFolder);
    io::refuseOverwritingInputs({{"--out", args.out}, {"--report", args.report}}, inputs.list());
    // BVH only, also behind a link: a link named x.bvh may name any file.
    std::error_code ec;
    if (std::filesystem::is_symlink(args.out, ec)) {
      const std::filesystem::path resolved = std::filesystem::weakly_canonical(args.out, ec);
      if (!endsWith(toLower(resolved.string()), ".bvh"))
        throw io::OutputError("--out " + args.out + " is a link to " + resolved.string() +
                              ", not a .bvh file: synth writes BVH only");
    }
  } catch (const std::exception& e) {
    std::cerr << "stepgraph synth: " << e.what() << "\n";
    return 1;
  }
  // The flags' values were checked against the option table as they were parsed.
  SynthesisRequest request = args.settings.request;
  request.origin = args.origin;
  request.target = args.target;
  request.vFromMps = args.vFromMps;
  request.vToMps = args.vToMps;
  SynthesisOptions options = args.settings.options;
  if (!args.skeleton.empty()) options.referenceTake = TakeRef::fromName(args.skeleton);
  try {
    // The clips baked beside the table: no capture is read or analysed again.
    const std::unique_ptr<ClipProvider> clips =
        pipeline::openClipDatabase(args.table, table, setFolder);
    const SynthesisResult result = synthesize(table, request, *clips, options);
    for (const std::string& w : result.warnings) std::cerr << "warning: " << w << "\n";
    io::writeBvh(result.motion, args.out);
    // The quality as written: the file read back, its contacts re-detected, nothing taken from
    // the plan (only where its seams and steps are and what was asked).
    io::SynthesisReportContext context(args.table, args.out);
    context.expectations = synthesisExpectations(result);
    QualityOptions qualityOptions;
    qualityOptions.steps = pipeline::tableStepConfig(table);
    context.quality = pipeline::measureWrittenFile(args.out, context.expectations, qualityOptions);
    context.qualitySource = "the BVH as written: " + args.out;
    if (!args.report.empty()) io::writeSynthesisReport(result, args.report, context);
    if (!args.quiet) {
      printSummary(result, std::cout);
      printQualitySummary(*context.quality, context.expectations, args.out, std::cout);
      std::cout << "wrote " << args.out << (args.report.empty() ? "" : " and " + args.report)
                << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    // The table is the input the request was made of: named first (its takes name themselves).
    std::cerr << "stepgraph synth: " << args.table << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void addSynthCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<SynthArgs>();
  auto* cmd = app.add_subcommand(
      "synth", "Synthesise a transition from a lookup table and export it as BVH");
  cmd->alias("synthesize");
  cmd->alias("synthesise");
  cmd->add_option("--table", args->table,
                  "Lookup table: DIR/lookup.json, or the output folder DIR of `stepgraph analyze`")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--from", args->origin, "Origin action (e.g. walk)")->required();
  cmd->add_option("--to", args->target, "Target action (e.g. run)")->required();
  // Finite: NaN passes every bounds comparison (the action's bounds check the range).
  cmd->add_option("--v-from", args->vFromMps, "Origin velocity, m/s (within the action's bounds)")
      ->required()
      ->check(finiteNumber(-1e12, 1e12));
  cmd->add_option("--v-to", args->vToMps, "Target velocity, m/s (within the action's bounds)")
      ->required()
      ->check(finiteNumber(-1e12, 1e12));
  cmd->add_option("--out", args->out, "Output BVH file (written atomically)")
      ->required()
      ->check(CLI::Validator(
          [](std::string& path) -> std::string {
            // BVH is the one format synth writes: a .fbx name over BVH bytes misleads every
            // tool that opens it.
            if (endsWith(toLower(path), ".bvh")) return {};
            return "'" + path + "': synth writes BVH only (supported: .bvh)";
          },
          "FILE.bvh"));
  cmd->add_option("--report", args->report, "Also write the synthesis report (JSON)");
  addSynthesisOptions(cmd, args->settings);
  cmd->add_option(
      "--skeleton", args->skeleton,
      "Take whose skeleton the output uses (a table take id, '" +
          std::string(TakeRef::mirrorSuffix()) +
          "' appended for its mirrored copy); default: the one most of the blend weight fits");
  cmd->add_flag("--quiet,-q", args->quiet, "Print warnings and errors only");
  cmd->callback([args, &exitCode] { exitCode = runSynth(*args); });
}

}  // namespace stepgraph::cli
