#pragma once
// The limits on what stepgraph reads: one table, enforced by every reader (BVH, ASF/AMC, C3D,
// the manifest, the JSON readers, clips.bin; every file through io::readFileText) and by the
// resampler, so that no input file, however hostile, can make a command allocate without bound,
// hang or overflow. Each limit's key, default and what it bounds are in the table itself
// (Limits.cpp, `limitSpecs()`), which `--list-limits` prints and docs/reliability.md holds
// (limitsMarkdown(), kept current by a test): sizes of a file and of a line, the frame time's
// range, frames, joints and nesting depth (of a skeleton or a JSON document), the memory of one
// motion's frames, the magnitude of a number in a motion file and the memory of the whole run.
//
// The shared takes use at most 2 MB, 2,752 frames, 38 joints and depth 9, so every default is a
// factor of 100 or more above real data. A limit is raised for one run with the command-line
// flag `--limit KEY=VALUE` (any stepgraph command); limitHint() says so in every message.
//
// The limits are process-wide: set them once at start-up (the CLI does, from its flags) before
// any reader runs; reading them is then free of synchronisation. Tests use ScopedLimits.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph {

struct Limits {
  std::uint64_t fileBytes = 256ull << 20;
  std::uint64_t lineBytes = 1ull << 20;
  double minFrameTimeS = 1e-4;
  double maxFrameTimeS = 10.0;
  std::int64_t frames = 1'000'000;
  std::int64_t joints = 10'000;
  std::int64_t depth = 1'000;
  std::uint64_t motionBytes = 256ull << 20;
  double valueMagnitude = 1e9;
  std::uint64_t memoryBytes = 8ull << 30;
};

/// Model memory per frame and joint: a local translation and a local rotation.
inline constexpr std::uint64_t kMotionBytesPerJointFrame = 56;

/// The limits in force (process-wide).
const Limits& limits();
/// Replaces the limits in force. Call before any reader runs (not thread-safe against readers).
void setLimits(const Limits& limits);

/// One entry of the table: its key, unit and meaning (for messages, --limit and the docs).
struct LimitSpec {
  std::string key;   ///< "frames"
  std::string unit;  ///< "bytes", "s", "frames", ... (empty for plain numbers)
  std::string doc;   ///< one line
};
const std::vector<LimitSpec>& limitSpecs();

/// The value of a limit as text ("1000000", "0.0001"). Throws std::invalid_argument for an
/// unknown key.
std::string limitValue(const Limits& limits, std::string_view key);
/// Sets one limit from text ("frames", "5000000"; sizes also take a K, M or G suffix: "2G").
/// Throws std::invalid_argument naming the key and what was expected (a positive finite number;
/// min_frame_time_s <= max_frame_time_s).
void setLimit(Limits& limits, std::string_view key, std::string_view value);
/// "KEY=VALUE" as given to --limit.
void setLimitAssignment(Limits& limits, std::string_view assignment);

/// "(limit frames = 1000000 frames per motion; raise it with --limit frames=N)": the tail every
/// message about an exceeded limit ends with.
std::string limitHint(std::string_view key);

/// The limit a motion of `frames` x `joints` would exceed ("frames", "joints" or
/// "motion_bytes"), or an empty view when it fits. Doubles, so that no product overflows.
std::string_view exceededMotionLimit(double frames, double joints);
/// "3000001 frames of 2 joints (321 MiB)", for messages.
std::string motionSizeText(double frames, double joints);

/// Thrown where no file or line is known (the resampler); readers throw io::ParseError with the
/// same wording instead. what() ends with limitHint(key).
class LimitError : public std::runtime_error {
 public:
  /// `hint` false: the message says itself what to do (a bound the limit does not set).
  LimitError(std::string key, const std::string& message, bool hint = true);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// The limits table in Markdown (docs/reliability.md, `stepgraph --list-limits`).
std::string limitsMarkdown();

/// Sets limits for a scope and restores the previous ones (tests).
class ScopedLimits {
 public:
  explicit ScopedLimits(const Limits& limits) : saved_(stepgraph::limits()) { setLimits(limits); }
  ~ScopedLimits() { setLimits(saved_); }
  ScopedLimits(const ScopedLimits&) = delete;
  ScopedLimits& operator=(const ScopedLimits&) = delete;

 private:
  Limits saved_;
};

}  // namespace stepgraph
