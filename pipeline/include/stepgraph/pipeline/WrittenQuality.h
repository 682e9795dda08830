#pragma once
// The quality of a synthesised motion as written: its BVH read back through io (the reader every
// user of the file goes through), its contacts re-detected by the project's step detector, and
// measured (analytics/MotionQuality.h). What `stepgraph synth --report` and the studio's
// synthesis panel show: nothing in it is taken from the plan that produced the motion.

#include <filesystem>
#include <string>
#include <string_view>

#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/analytics/MotionQuality.h"

namespace stepgraph::pipeline {

/// The step detector the table's analysis used (its provenance), the defaults where the table
/// records none. Throws std::invalid_argument for a malformed parameter.
StepConfig tableStepConfig(const LookupTable& table);

/// `bvhText` (as io::bvhToString wrote it) read back and measured. Throws io::ParseError for
/// text that is not BVH, std::invalid_argument for a motion without feet.
MotionQuality measureWrittenBvh(std::string_view bvhText, const std::string& displayName,
                                const QualityExpectations& expectations,
                                const QualityOptions& options = {});
/// The same for a BVH file.
MotionQuality measureWrittenFile(const std::filesystem::path& bvh,
                                 const QualityExpectations& expectations,
                                 const QualityOptions& options = {});
/// The same for any motion file io loads (BVH, ASF/AMC, C3D: io::loadMotion), a capture as
/// well as a synthesis: `stepgraph measure`.
MotionQuality measureMotionFile(const std::filesystem::path& motion,
                                const QualityExpectations& expectations,
                                const QualityOptions& options = {});

}  // namespace stepgraph::pipeline
