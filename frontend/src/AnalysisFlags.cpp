// The analysis flags, bound and read once (AnalysisFlags.h).
#include "stepgraph/frontend/AnalysisFlags.h"

#include <iostream>

#include "stepgraph/frontend/FrontEnd.h"
#include "stepgraph/io/AnalysisConfig.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::cli {

void addAnalysisFlags(CLI::App* cmd, AnalysisFlags& flags, unsigned which,
                      const std::string& context) {
  if ((which & kConfigFlag) != 0u)
    cmd->add_option("--config,-c", flags.config,
                    "Analysis config (JSON, docs/config.md)" + context);
  if ((which & kNoMirrorFlag) != 0u)
    cmd->add_flag("--no-mirror", flags.noMirror,
                  "Do not add mirrored copies of the takes" + context);
  if ((which & kNoResampleFlag) != 0u)
    cmd->add_flag("--no-resample", flags.noResample,
                  "Analyse at each take's own frame rate" + context);
}

AnalysisOptions analysisOptionsFrom(const AnalysisFlags& flags, const AnalysisOptions& base) {
  AnalysisOptions options = base;
  // The limits: those in force (the defaults and --limit), then the config's, then --limit's
  // again (the flag wins over the file).
  options.limits = limits();
  if (!flags.config.empty()) {
    setCurrentFile(flags.config);
    io::readAnalysisConfigInto(flags.config, options);
  }
  copyLimits(options.limits, limits(), commandLineLimitKeys());
  if (!(options.limits.minFrameTimeS <= options.limits.maxFrameTimeS)) {
    throw io::ParseError(flags.config, 0,
                         "limits: expected min_frame_time_s <= max_frame_time_s, got " +
                             limitValue(options.limits, "min_frame_time_s") + " > " +
                             limitValue(options.limits, "max_frame_time_s"));
  }
  if (flags.noMirror) options.mirror = false;
  if (flags.noResample) options.resample = false;
  return options;
}

bool readAnalysisFlags(const char* command, const AnalysisFlags& flags, AnalysisOptions& options) {
  try {
    options = analysisOptionsFrom(flags, options);
    // In force before any take is read (the config file itself was read under the flags').
    setLimits(options.limits);
    return true;
  } catch (const io::ParseError& e) {
    std::cerr << "stepgraph " << command << ": config: " << e.what() << "\n";
    return false;
  }
}

}  // namespace stepgraph::cli
