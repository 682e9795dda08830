#include "stepgraph/pipeline/WrittenQuality.h"

#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::pipeline {

StepConfig tableStepConfig(const LookupTable& table) {
  return optionsFromParameters(table.provenance.parameters).steps;
}

MotionQuality measureWrittenBvh(std::string_view bvhText, const std::string& displayName,
                                const QualityExpectations& expectations,
                                const QualityOptions& options) {
  return measureMotionQuality(io::readBvhText(bvhText, displayName), expectations, options);
}

MotionQuality measureWrittenFile(const std::filesystem::path& bvh,
                                 const QualityExpectations& expectations,
                                 const QualityOptions& options) {
  return measureMotionQuality(io::readBvh(bvh), expectations, options);
}

MotionQuality measureMotionFile(const std::filesystem::path& motion,
                                const QualityExpectations& expectations,
                                const QualityOptions& options) {
  return measureMotionQuality(io::loadMotion(motion), expectations, options);
}

}  // namespace stepgraph::pipeline
