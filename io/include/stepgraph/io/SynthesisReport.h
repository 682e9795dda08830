#pragma once
// The synthesis report, JSON schema "stepgraph.synthesis/1" (docs/synthesis-report.md): per
// step the wanted and achieved velocity, the clips and their weights and the output frames;
// the seam frames; the quality metrics; warnings. Read by `stepgraph render` and the studio.
// Keys listed in CONTRACTS.md are kept; everything else is an addition.

#include <filesystem>
#include <string>

#include "stepgraph/analytics/Synthesis.h"

namespace stepgraph::io {

inline constexpr const char* kSynthesisReportSchema = "stepgraph.synthesis/1";

struct SynthesisReportContext {
  std::string tablePath;   ///< the lookup table synthesised from (may be empty)
  std::string motionPath;  ///< the exported motion (may be empty)
};

std::string synthesisReportToJson(const SynthesisResult& result,
                                  const SynthesisReportContext& context = {});
/// Writes atomically.
void writeSynthesisReport(const SynthesisResult& result, const std::filesystem::path& path,
                          const SynthesisReportContext& context = {});

}  // namespace stepgraph::io
