#pragma once
// The synthesis report, JSON schema "stepgraph.synthesis/1" (docs/synthesis-report.md): per
// step the wanted and achieved velocity, the clips and their weights and the output frames;
// the seam frames; the quality metrics; warnings. Read by `stepgraph render` and the studio.
// Keys listed in CONTRACTS.md are kept; everything else is an addition.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "stepgraph/analytics/MotionQuality.h"
#include "stepgraph/analytics/Synthesis.h"
#include "stepgraph/analytics/SynthesisAcceptance.h"

namespace stepgraph::io {

inline constexpr const char* kSynthesisReportSchema = "stepgraph.synthesis/1";

struct SynthesisReportContext {
  SynthesisReportContext() = default;
  SynthesisReportContext(std::string table, std::string motion)
      : tablePath(std::move(table)), motionPath(std::move(motion)) {}
  std::string tablePath;   ///< the lookup table synthesised from (may be empty)
  std::string motionPath;  ///< the exported motion (may be empty)
  /// The quality measured on the motion as written (re-read, contacts re-detected): the
  /// report's "quality" section. Absent: the report has none.
  std::optional<MotionQuality> quality;
  std::string qualitySource;         ///< what was measured ("the BVH as written: FILE")
  QualityExpectations expectations;  ///< what the quality was judged against
};

/// The "quality" section alone (as synthesisReportToJson writes it), with its acceptance checks.
std::string motionQualityToJson(const MotionQuality& quality,
                                const QualityExpectations& expectations, const std::string& source);

/// What a synthesis report says about where to look in its motion and what was asked of it
/// (seams and the ends of rest holds, steps and their wanted speeds, the foot lock's spans from
/// metrics.contacts, the request's velocities and rest ends): never its measurements. Throws
/// ParseError naming the file (and line) for a document that is not a synthesis report.
QualityExpectations synthesisExpectationsFromJson(std::string_view text,
                                                  const std::string& displayName);
QualityExpectations readSynthesisExpectations(const std::filesystem::path& path);

std::string synthesisReportToJson(const SynthesisResult& result,
                                  const SynthesisReportContext& context = {});
/// Writes atomically.
void writeSynthesisReport(const SynthesisResult& result, const std::filesystem::path& path,
                          const SynthesisReportContext& context = {});

}  // namespace stepgraph::io
