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
  if (!flags.config.empty()) {
    setCurrentFile(flags.config);
    io::readAnalysisConfigInto(flags.config, options);
  }
  if (flags.noMirror) options.mirror = false;
  if (flags.noResample) options.resample = false;
  return options;
}

bool readAnalysisFlags(const char* command, const AnalysisFlags& flags, AnalysisOptions& options) {
  try {
    options = analysisOptionsFrom(flags, options);
    return true;
  } catch (const io::ParseError& e) {
    std::cerr << "stepgraph " << command << ": config: " << e.what() << "\n";
    return false;
  }
}

}  // namespace stepgraph::cli
