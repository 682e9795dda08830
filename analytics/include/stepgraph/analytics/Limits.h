#pragma once
// The limits on what stepgraph reads, enforced by every reader (BVH, ASF/AMC, C3D, the manifest,
// the JSON readers, clips.bin; every file through io::readFileText) and by the resampler, so that
// no input file, however hostile, can make a command allocate without bound, hang or overflow:
// sizes of a file and of a line, the frame time's range, frames, joints and nesting depth (of a
// skeleton or a JSON document), the memory of one motion's frames, the magnitude of a number in
// a motion file and the memory of the whole run.
//
// Each limit is a row of the option table (resources/options/options.json, group "limits"): its
// key, default, range, unit and help come from there, like every other option's; the struct
// below keeps its initialisers, which a test checks against the rows. A limit is set for one run
// by `--limit KEY=VALUE` (any stepgraph command; limitHint() says so in every message) or by the
// config file's "limits" section (analyze, evaluate, inspect --contacts; the flag wins).
// `--list-limits` prints the table, docs/reliability.md and docs/config.md hold it.
//
// The defaults admit a 2-hour 240 Hz capture of 100 joints (1.73 M frames, 4.5 GiB of motion,
// a BVH of about 5 GB) on a 24 GiB machine (docs/performance.md, "Long captures") and still
// stop what no capture is: a 1 KB file declaring 10 M frames, a skeleton of 10,001 joints.
//
// The limits are process-wide: set them once at start-up (the CLI does, from its flags and the
// config) before any reader runs; reading them is then free of synchronisation. Tests use
// ScopedLimits.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph {

struct Limits {
  std::uint64_t fileBytes = 8ull << 30;
  std::uint64_t lineBytes = 1ull << 20;
  double minFrameTimeS = 1e-4;
  double maxFrameTimeS = 10.0;
  std::int64_t frames = 4'000'000;
  std::int64_t joints = 10'000;
  std::int64_t depth = 1'000;
  std::uint64_t motionBytes = 8ull << 30;
  double valueMagnitude = 1e9;
  std::uint64_t memoryBytes = 16ull << 30;
};

/// Model memory per frame and joint: a local translation and a local rotation in floats
/// (Motion.h).
inline constexpr std::uint64_t kMotionBytesPerJointFrame = 28;
/// ... and per frame: the root's translation in doubles.
inline constexpr std::uint64_t kMotionBytesPerFrame = 24;
/// The memory of a motion of `frames` x `joints` (doubles: no product overflows).
inline double motionBytes(double frames, double joints) {
  return frames * (joints * static_cast<double>(kMotionBytesPerJointFrame) +
                   static_cast<double>(kMotionBytesPerFrame));
}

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

/// "(limit frames = 4000000 frames per motion; raise it with --limit frames=N)": the tail every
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

/// Copies the limits named by `keys` ("frames", ...) from `from` into `into`: a config file's
/// limits under those given on the command line. Throws std::invalid_argument for an unknown
/// key.
void copyLimits(Limits& into, const Limits& from, const std::vector<std::string>& keys);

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
