#include "stepgraph/io/ClipDatabaseFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace fs = std::filesystem;

namespace {

// Fuzz builds skip the checksums (OSS-Fuzz's convention): random bytes never match a
// checksum, and the decoder behind it must survive any bytes too.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kVerifyChecksums = false;
#else
constexpr bool kVerifyChecksums = true;
#endif

constexpr char kMagic[8] = {'S', 'G', 'C', 'L', 'I', 'P', 'D', 'B'};
constexpr std::uint32_t kByteOrderTag = 0x01020304u;
constexpr std::size_t kHeaderBytes = 80;
// Bounds on what a block may declare, checked before anything is allocated: far above any
// real capture (a 10-minute take at 60 fps has 36,000 frames), far below what would exhaust
// memory.
constexpr std::uint32_t kMaxFrames = 10'000'000;
constexpr std::uint32_t kMaxJoints = 100'000;
constexpr std::uint32_t kMaxStringBytes = 1u << 20;
constexpr std::uint32_t kMaxListItems = 1'000'000;

// --- writing ----------------------------------------------------------------------------------

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void i32(std::int32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes_.append(s);
  }
  void strings(const std::vector<std::string>& list) {
    u32(static_cast<std::uint32_t>(list.size()));
    for (const std::string& s : list) str(s);
  }
  void raw(const void* data, std::size_t n) {
    // An empty vector's data() may be null; append(nullptr, 0) is still undefined.
    if (n > 0) bytes_.append(static_cast<const char*>(data), n);
  }
  void align8() {
    while (bytes_.size() % 8 != 0) bytes_.push_back('\0');
  }
  std::size_t size() const { return bytes_.size(); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

void writeContacts(ByteWriter& w, const CopyContacts& c) {
  w.u32(static_cast<std::uint32_t>(c.left.size()));
  w.raw(c.left.data(), c.left.size());
  w.u32(static_cast<std::uint32_t>(c.right.size()));
  w.raw(c.right.data(), c.right.size());
  w.align8();
  w.u32(static_cast<std::uint32_t>(c.supportHeightM.size()));
  w.u32(0);  // keeps the doubles aligned
  w.raw(c.supportHeightM.data(), c.supportHeightM.size() * sizeof(double));
  w.f64(c.floorHeightM);
}

// Whether every frame of a joint's channel equals frame 0 (then it is stored once).
template <typename Get>
bool constantOverFrames(int frames, Get get) {
  for (int f = 1; f < frames; ++f) {
    if (std::memcmp(get(f).data(), get(0).data(), sizeof(double) * get(0).size()) != 0)
      return false;
  }
  return true;
}

void writeSkeleton(ByteWriter& w, const Skeleton& skeleton) {
  w.u32(static_cast<std::uint32_t>(skeleton.jointCount()));
  for (const Joint& j : skeleton.joints()) {
    w.str(j.name);
    w.i32(j.parent);
    w.raw(j.restOffsetM.data(), 3 * sizeof(double));
    w.u8(j.isEndSite ? 1 : 0);
    w.u32(static_cast<std::uint32_t>(j.channels.size()));
    for (Channel c : j.channels) w.u8(static_cast<std::uint8_t>(c));
  }
}

// A take's block: everything but its skeleton, which the index holds (a synthesis checks the
// skeletons of every take it considers, and decodes only the takes it blends).
void writeTake(ByteWriter& w, const BakedTake& take) {
  const Motion& m = take.prepared;
  const int frames = m.frameCount(), joints = m.jointCount();
  w.str(take.id);
  w.f64(m.frameTimeS());
  w.u32(static_cast<std::uint32_t>(frames));
  w.u32(static_cast<std::uint32_t>(joints));
  w.u8(static_cast<std::uint8_t>(m.upAxis()));
  const MotionSource& src = m.source();
  w.str(src.path);
  w.str(src.format);
  w.f64(src.unitScaleM);
  w.str(src.unitsGuess);
  w.i32(src.fileFrameOffset);
  w.i32(src.fileFrameCount);
  w.strings(src.warnings);
  w.strings(src.notes);
  w.u32(static_cast<std::uint32_t>(src.anomalies.size()));
  for (const Anomaly& a : src.anomalies) {
    w.u8(static_cast<std::uint8_t>(a.kind));
    w.i32(a.frame);
    w.str(a.message);
  }
  // Per joint: is its rotation (translation) the same in every frame? Most joints never
  // translate, and end sites never rotate: storing those once halves the file.
  std::vector<std::uint8_t> rotationConstant(static_cast<size_t>(joints));
  std::vector<std::uint8_t> translationConstant(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    rotationConstant[static_cast<size_t>(j)] =
        constantOverFrames(frames, [&](int f) { return m.localRotation(f, j).coeffs(); });
    translationConstant[static_cast<size_t>(j)] =
        constantOverFrames(frames, [&](int f) { return m.localTranslationM(f, j); });
  }
  w.raw(rotationConstant.data(), rotationConstant.size());
  w.raw(translationConstant.data(), translationConstant.size());
  w.align8();
  for (int j = 0; j < joints; ++j) {
    const int stored = rotationConstant[static_cast<size_t>(j)] ? std::min(frames, 1) : frames;
    for (int f = 0; f < stored; ++f)
      w.raw(m.localRotation(f, j).coeffs().data(), 4 * sizeof(double));
  }
  for (int j = 0; j < joints; ++j) {
    const int stored = translationConstant[static_cast<size_t>(j)] ? std::min(frames, 1) : frames;
    for (int f = 0; f < stored; ++f) w.raw(m.localTranslationM(f, j).data(), 3 * sizeof(double));
  }
  w.u8(take.mirrored ? 2 : 1);
  w.align8();
  writeContacts(w, take.original);
  if (take.mirrored) writeContacts(w, *take.mirrored);
}

// --- reading ----------------------------------------------------------------------------------

// Bounds-checked reads from a byte range; every failure names the file, the byte and what
// was expected.
class ByteReader {
 public:
  ByteReader(const unsigned char* begin, std::size_t size, std::uint64_t base, std::string file,
             std::string what)
      : begin_(begin), size_(size), base_(base), file_(std::move(file)), what_(std::move(what)) {}

  [[noreturn]] void fail(const std::string& expected) const {
    throw ParseError(file_, 0,
                     what_ + ", byte " + std::to_string(base_ + pos_) + ": expected " + expected +
                         " (the clip database is damaged: re-run `stepgraph analyze` to "
                         "rebuild it)");
  }
  const unsigned char* take(std::size_t n, const char* expected) {
    if (n > size_ - pos_) fail(std::string(expected) + ", found the end of the block");
    const unsigned char* p = begin_ + pos_;
    pos_ += n;
    return p;
  }
  template <typename T>
  T value(const char* expected) {
    T v;
    std::memcpy(&v, take(sizeof v, expected), sizeof v);
    return v;
  }
  std::uint8_t u8(const char* e) { return value<std::uint8_t>(e); }
  std::uint32_t u32(const char* e) { return value<std::uint32_t>(e); }
  std::int32_t i32(const char* e) { return value<std::int32_t>(e); }
  std::uint64_t u64(const char* e) { return value<std::uint64_t>(e); }
  double f64(const char* e) { return value<double>(e); }
  double finite(const char* e) {
    const double v = f64(e);
    if (!std::isfinite(v)) fail(std::string(e) + " (a finite number)");
    return v;
  }
  /// A count of items each taking at least `minBytes` of the block: checked against what is
  /// left of it before anything is allocated for the items.
  std::uint32_t count(std::uint32_t max, const char* e, std::size_t minBytes = 0) {
    const std::uint32_t n = u32(e);
    if (n > max) fail(std::string(e) + " of at most " + std::to_string(max));
    if (minBytes > 0 && static_cast<std::uint64_t>(n) * minBytes > size_ - pos_)
      fail(std::string(e) + " that the block can hold, found " + std::to_string(n));
    return n;
  }
  /// A value the block may hold but this run may not: a limit of limits() (docs/reliability.md),
  /// refused before allocating, naming the flag that raises it.
  [[noreturn]] void failLimit(const std::string& what, std::string_view limit) const {
    throw ParseError(
        file_, 0,
        what_ + ", byte " + std::to_string(base_ + pos_) + ": " + what + " " + limitHint(limit));
  }
  std::string str(const char* e) {
    const std::uint32_t n = count(kMaxStringBytes, e);
    const unsigned char* p = take(n, e);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  std::vector<std::string> strings(const char* e) {
    std::vector<std::string> out(count(kMaxListItems, e, sizeof(std::uint32_t)));
    for (std::string& s : out) s = str(e);
    return out;
  }
  void align8() {
    const std::size_t padded = (pos_ + 7) / 8 * 8;
    take(padded - pos_, "padding");
  }
  std::size_t position() const { return pos_; }
  std::size_t size() const { return size_; }

 private:
  const unsigned char* begin_;
  std::size_t size_;
  std::uint64_t base_;
  std::size_t pos_ = 0;
  std::string file_, what_;
};

CopyContacts readContacts(ByteReader& r, int frames) {
  CopyContacts c;
  const std::uint32_t left = r.count(kMaxFrames, "left contact frame count");
  if (static_cast<int>(left) != frames) r.fail("one left contact flag per frame");
  const unsigned char* l = r.take(left, "left contact flags");
  c.left.assign(l, l + left);
  const std::uint32_t right = r.count(kMaxFrames, "right contact frame count");
  if (static_cast<int>(right) != frames) r.fail("one right contact flag per frame");
  const unsigned char* rr = r.take(right, "right contact flags");
  c.right.assign(rr, rr + right);
  r.align8();
  const std::uint32_t support = r.count(kMaxFrames, "support level count");
  if (support != 0 && static_cast<int>(support) != frames)
    r.fail("no support level or one per frame");
  r.u32("padding");
  const unsigned char* levels = r.take(support * sizeof(double), "support levels");
  c.supportHeightM.resize(support);
  if (support > 0) std::memcpy(c.supportHeightM.data(), levels, support * sizeof(double));
  c.floorHeightM = r.finite("floor height");
  return c;
}

Skeleton readSkeleton(ByteReader& r) {
  const std::uint32_t joints = r.count(kMaxJoints, "joint count");
  if (joints == 0) r.fail("at least one joint");
  Skeleton skeleton;
  for (std::uint32_t j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = r.str("joint name");
    joint.parent = r.i32("joint parent");
    if (joint.parent < -1 || joint.parent >= static_cast<std::int32_t>(j) ||
        (j == 0) != (joint.parent == -1))
      r.fail("a parent listed before its joint (the root first, with parent -1)");
    for (int k = 0; k < 3; ++k) joint.restOffsetM[k] = r.finite("joint offset");
    joint.isEndSite = r.u8("end-site flag") != 0;
    const std::uint32_t channels = r.count(6, "channel count");
    for (std::uint32_t c = 0; c < channels; ++c) {
      const std::uint8_t ch = r.u8("channel");
      if (ch > static_cast<std::uint8_t>(Channel::Zrotation)) r.fail("a channel 0..5");
      joint.channels.push_back(static_cast<Channel>(ch));
    }
    skeleton.addJoint(std::move(joint));
  }
  return skeleton;
}

BakedTake readTake(ByteReader& r, Skeleton skeleton) {
  BakedTake take;
  take.id = r.str("take id");
  const double frameTimeS = r.finite("frame time");
  if (!(frameTimeS > 0.0)) r.fail("a frame time > 0");
  const std::uint32_t frames = r.count(kMaxFrames, "frame count");
  const std::uint32_t joints = r.count(kMaxJoints, "joint count");
  if (joints == 0) r.fail("at least one joint");
  const std::uint8_t up = r.u8("up axis");
  if (up > 2) r.fail("an up axis 0, 1 or 2");
  MotionSource src;
  src.path = r.str("source path");
  src.format = r.str("source format");
  src.unitScaleM = r.finite("unit scale");
  src.unitsGuess = r.str("units guess");
  src.fileFrameOffset = r.i32("file frame offset");
  src.fileFrameCount = r.i32("file frame count");
  src.warnings = r.strings("warnings");
  src.notes = r.strings("notes");
  const std::uint32_t anomalies = r.count(kMaxListItems, "anomaly count", 9);
  for (std::uint32_t i = 0; i < anomalies; ++i) {
    Anomaly a{Anomaly::Kind::TPoseFrame, 0, {}};
    const std::uint8_t kind = r.u8("anomaly kind");
    if (kind > static_cast<std::uint8_t>(Anomaly::Kind::RootTeleport)) r.fail("an anomaly kind");
    a.kind = static_cast<Anomaly::Kind>(kind);
    a.frame = r.i32("anomaly frame");
    a.message = r.str("anomaly message");
    src.anomalies.push_back(std::move(a));
  }
  if (static_cast<int>(joints) != skeleton.jointCount())
    r.fail(std::to_string(skeleton.jointCount()) + " joints, as the take's skeleton in the index");
  const unsigned char* rotationConstant = r.take(joints, "rotation flags");
  const unsigned char* translationConstant = r.take(joints, "translation flags");
  r.align8();
  // Check the block holds every stored frame before allocating the motion.
  std::uint64_t rotationValues = 0, translationValues = 0;
  for (std::uint32_t j = 0; j < joints; ++j) {
    rotationValues += rotationConstant[j] ? std::min<std::uint32_t>(frames, 1) : frames;
    translationValues += translationConstant[j] ? std::min<std::uint32_t>(frames, 1) : frames;
  }
  const std::uint64_t needed = (rotationValues * 4 + translationValues * 3) * sizeof(double);
  if (needed > r.size() - r.position()) r.fail("the stored frames, found a shorter block");
  // A joint stored once stands for all its frames: a small block can declare a motion of any
  // size (10 million frames of constant joints asked for 17 GB), and the checksums, which
  // anyone can recompute, do not stop a crafted one. The motion must fit this run's limits, as
  // a motion read from a BVH file must, before it is allocated.
  if (frames > static_cast<std::uint64_t>(limits().frames))
    r.failLimit("a take of " + std::to_string(frames) + " frames is too long", "frames");
  if (joints > static_cast<std::uint64_t>(limits().joints))
    r.failLimit("a take of " + std::to_string(joints) + " joints is too large", "joints");
  if (const std::string_view exceeded = exceededMotionLimit(frames, joints); !exceeded.empty())
    r.failLimit("a motion of " + motionSizeText(frames, joints) + " is too large", exceeded);
  // Within the limits, which admit long captures, a crafted block could still ask for
  // gigabytes from a few kilobytes. A real block pays for its frames (the joints that move, the
  // contacts of every frame): as a BVH's motion must fit its text (checkMotionSize), the motion
  // a block declares must fit 64 times its bytes, plus 64 MiB.
  if (motionBytes(frames, joints) > 64.0 * static_cast<double>(r.size()) + 64.0 * 1048576.0)
    r.fail("a motion that fits its block, found a motion of " + motionSizeText(frames, joints) +
           ", which is too large for a block of " + std::to_string(r.size()) + " bytes");

  const int f = static_cast<int>(frames);
  // Each joint's values are contiguous in the block (joint-major), the motion keeps them
  // frame-major: one bounds check per joint, then the frames appended one by one (no rest
  // pose filled in first only to be overwritten: it was 12 % of synth's time).
  auto values = [&](std::size_t count, const char* what) {
    const auto* p = reinterpret_cast<const unsigned char*>(r.take(count * sizeof(double), what));
    for (std::size_t i = 0; i < count; ++i) {
      double v;
      std::memcpy(&v, p + i * sizeof(double), sizeof v);
      if (!std::isfinite(v)) r.fail(std::string("finite ") + what + "s");
    }
    return p;
  };
  std::vector<const unsigned char*> rotationValuesOf(joints), translationValuesOf(joints);
  for (std::uint32_t j = 0; j < joints && f > 0; ++j)
    rotationValuesOf[j] = values((rotationConstant[j] ? 1 : frames) * 4, "rotation");
  for (std::uint32_t j = 0; j < joints && f > 0; ++j)
    translationValuesOf[j] = values((translationConstant[j] ? 1 : frames) * 3, "translation");

  Motion m(std::move(skeleton), frameTimeS, 0);
  m.setUpAxis(static_cast<Axis>(up));
  m.reserveFrames(f);
  std::vector<Eigen::Quaterniond> rotations(joints);
  std::vector<Eigen::Vector3d> translations(joints);
  for (int k = 0; k < f; ++k) {
    for (std::uint32_t j = 0; j < joints; ++j) {
      const std::size_t rotationAt = rotationConstant[j] ? 0 : static_cast<std::size_t>(k);
      std::memcpy(rotations[j].coeffs().data(),
                  rotationValuesOf[j] + rotationAt * 4 * sizeof(double), 4 * sizeof(double));
      const std::size_t translationAt = translationConstant[j] ? 0 : static_cast<std::size_t>(k);
      std::memcpy(translations[j].data(),
                  translationValuesOf[j] + translationAt * 3 * sizeof(double), 3 * sizeof(double));
    }
    m.appendFrame(translations.data(), rotations.data());
  }
  m.source() = std::move(src);
  take.prepared = std::move(m);
  const std::uint8_t copies = r.u8("copy count");
  if (copies != 1 && copies != 2) r.fail("1 or 2 copies");
  r.align8();
  take.original = readContacts(r, f);
  if (copies == 2) take.mirrored = readContacts(r, f);
  if (r.position() != r.size()) r.fail("the end of the block");
  return take;
}

struct IndexEntry {
  std::uint64_t offset = 0, size = 0, checksum = 0;
  Skeleton skeleton;
};

}  // namespace

std::uint64_t clipChecksum64(const void* data, std::size_t bytes) {
  constexpr std::uint64_t kPrime = 0x100000001b3ull;
  static_assert(kByteOrderTag == 0x01020304u, "words are read in the file's byte order");
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::size_t n = bytes;
  for (; n >= 8; n -= 8, p += 8) {
    std::uint64_t word;
    std::memcpy(&word, p, sizeof word);  // little-endian: the byte-order tag refuses the other
    h = (h ^ word) * kPrime;
  }
  if (n > 0) {
    std::uint64_t word = 0;
    std::memcpy(&word, p, n);  // the low bytes, the rest zero
    h = (h ^ word) * kPrime;
  }
  return (h ^ static_cast<std::uint64_t>(bytes)) * kPrime;
}

std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

namespace {

// Where each block goes and the header and index that describe them: the same bytes whether
// the blocks come from memory (encodeClipDatabase) or from a spool (ClipDatabaseSpool).
struct Layout {
  std::vector<std::uint64_t> offsets;  ///< per block, in the order given
  std::string header, index;           ///< header padded to kHeaderBytes
  std::uint64_t indexOffset = 0, fileBytes = 0;
  std::string digest;
};

std::uint64_t padded8(std::uint64_t n) {
  return (n + 7) / 8 * 8;
}

// `blocks`: sorted by id.
Layout layOut(const std::vector<std::pair<std::string, const IndexEntry*>>& blocks,
              const std::vector<ClipPreference>& clipPreferences, Axis lateralAxis,
              std::uint64_t tableDigest) {
  Layout out;
  std::uint64_t at = kHeaderBytes;
  for (const auto& b : blocks) {
    out.offsets.push_back(at);
    at += padded8(b.second->size);
  }
  ByteWriter indexBytes;
  indexBytes.u32(static_cast<std::uint32_t>(blocks.size()));
  std::map<std::string, std::uint32_t> position;
  for (size_t i = 0; i < blocks.size(); ++i) {
    const IndexEntry& e = *blocks[i].second;
    position.emplace(blocks[i].first, static_cast<std::uint32_t>(position.size()));
    indexBytes.str(blocks[i].first);
    indexBytes.u64(out.offsets[i]);
    indexBytes.u64(e.size);
    indexBytes.u64(e.checksum);
    writeSkeleton(indexBytes, e.skeleton);
  }
  std::uint32_t preferences = 0;
  for (const ClipPreference& p : clipPreferences) preferences += position.count(p.take.id) ? 1 : 0;
  indexBytes.u32(preferences);
  for (const ClipPreference& p : clipPreferences) {
    const auto pos = position.find(p.take.id);
    if (pos == position.end()) continue;
    indexBytes.u32(pos->second);
    indexBytes.u8(p.take.mirrored ? 1 : 0);
    indexBytes.i32(p.startFrame);
    indexBytes.i32(p.endFrame);
    indexBytes.str(p.action);
    indexBytes.u8(p.traits.gaitStep ? 1 : 0);
    indexBytes.u8(p.traits.climbs ? 1 : 0);
    indexBytes.f64(p.traits.travelVsFacingDeg);
    indexBytes.f64(p.traits.turnDeg);
    indexBytes.u8(p.traits.trailingDownAtStart ? 1 : 0);
    indexBytes.u8(p.traits.stanceDownAtEnd ? 1 : 0);
    for (const auto& e : p.traits.feet)
      for (const auto& foot : e)
        for (double v : foot) indexBytes.f64(v);
    indexBytes.i32(p.traits.flightFrames);
    indexBytes.f64(p.traits.flightGravityMps2);
  }
  out.indexOffset = at;
  out.fileBytes = at + indexBytes.size();

  ByteWriter header;
  header.raw(kMagic, sizeof kMagic);
  header.u32(kClipDatabaseVersion);
  header.u32(kByteOrderTag);
  header.u64(out.fileBytes);
  header.u32(static_cast<std::uint32_t>(blocks.size()));
  header.u32(static_cast<std::uint32_t>(lateralAxis));
  header.u64(tableDigest);
  header.u64(out.indexOffset);
  header.u64(indexBytes.size());
  header.u64(clipChecksum64(indexBytes.bytes().data(), indexBytes.size()));
  // The database digest covers the header so far (and so the index checksum, which covers
  // every block's checksum).
  const std::uint64_t digest = clipChecksum64(header.bytes().data(), header.size());
  header.u64(digest);
  out.digest = hex64(digest);
  out.header = std::move(header.bytes());
  out.header.resize(kHeaderBytes, '\0');
  out.index = std::move(indexBytes.bytes());
  return out;
}

// A take's block and its index entry (offset filled in by layOut).
IndexEntry encodeBlock(const BakedTake& take, ByteWriter& block) {
  writeTake(block, take);
  IndexEntry e;
  e.size = block.size();
  e.checksum = clipChecksum64(block.bytes().data(), block.size());
  e.skeleton = take.prepared.skeleton();
  return e;
}

const std::string kPadding(8, '\0');

}  // namespace

EncodedClipDatabase encodeClipDatabase(const BakedClips& clips, std::uint64_t tableDigest,
                                       const std::string& fileName) {
  std::vector<const BakedTake*> sorted;
  for (const BakedTake& t : clips.takes) sorted.push_back(&t);
  std::sort(sorted.begin(), sorted.end(),
            [](const BakedTake* a, const BakedTake* b) { return a->id < b->id; });
  std::vector<ByteWriter> blocks(sorted.size());
  std::vector<IndexEntry> entries;
  for (size_t i = 0; i < sorted.size(); ++i) entries.push_back(encodeBlock(*sorted[i], blocks[i]));
  std::vector<std::pair<std::string, const IndexEntry*>> named;
  for (size_t i = 0; i < sorted.size(); ++i) named.emplace_back(sorted[i]->id, &entries[i]);
  const Layout layout = layOut(named, clips.preferences, clips.lateralAxis, tableDigest);

  EncodedClipDatabase out;
  out.ref.file = fileName;
  out.ref.bytes = layout.fileBytes;
  out.ref.digest = layout.digest;
  out.bytes.reserve(layout.fileBytes);
  out.bytes += layout.header;
  for (ByteWriter& b : blocks) {
    out.bytes += b.bytes();
    out.bytes.append(padded8(b.size()) - b.size(), '\0');
  }
  out.bytes += layout.index;
  return out;
}

// --- the spool ---------------------------------------------------------------------------------

struct ClipDatabaseSpool::Impl {
  Axis lateralAxis = Axis::X;
  int fd = -1;
  std::mutex mutex;
  std::uint64_t end = 0;  ///< bytes spooled
  struct Spooled {
    std::uint64_t at = 0;  ///< offset in the spool
    IndexEntry entry;      ///< its size, checksum and skeleton
  };
  std::map<std::string, Spooled> takes;
  ~Impl() {
    if (fd >= 0) ::close(fd);
  }
  /// Appends a block (its entry made) under the lock.
  void spool(const std::string& id, const std::string& bytes, IndexEntry entry);
  [[noreturn]] void fail(const std::string& what, int err) const {
    throw OutputError("the clip database's spool (an unnamed file in " +
                      fs::temp_directory_path().string() + "): cannot " + what + ": " +
                      std::strerror(err));
  }
  std::string read(std::uint64_t offset, std::uint64_t n) const {
    std::string bytes(n, '\0');
    std::uint64_t done = 0;
    while (done < n) {
      const ssize_t got =
          ::pread(fd, bytes.data() + done, n - done, static_cast<off_t>(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) fail("read it back", got < 0 ? errno : EIO);
      done += static_cast<std::uint64_t>(got);
    }
    return bytes;
  }
};

ClipDatabaseSpool::ClipDatabaseSpool(Axis lateralAxis) : impl_(std::make_unique<Impl>()) {
  impl_->lateralAxis = lateralAxis;
  const fs::path folder = fs::temp_directory_path();
  // Unnamed (O_TMPFILE): it goes with the process, whatever ends it. A file system without
  // O_TMPFILE gets a named file, unlinked at once.
  impl_->fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (impl_->fd < 0) {
    std::string name = (folder / ".stepgraph-clips-XXXXXX").string();
    impl_->fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (impl_->fd < 0) impl_->fail("create it", errno);
    ::unlink(name.c_str());
  }
}

ClipDatabaseSpool::~ClipDatabaseSpool() = default;

Axis ClipDatabaseSpool::lateralAxis() const {
  return impl_->lateralAxis;
}

void ClipDatabaseSpool::add(const BakedTake& take) {
  ByteWriter block;
  IndexEntry entry = encodeBlock(take, block);  // outside the lock: the encoding is the work
  impl_->spool(take.id, block.bytes(), std::move(entry));
}

void ClipDatabaseSpool::addBlock(const std::string& id, const std::string& block,
                                 std::uint64_t checksum, const Skeleton& skeleton) {
  IndexEntry entry;
  entry.size = block.size();
  entry.checksum = checksum;
  entry.skeleton = skeleton;
  impl_->spool(id, block, std::move(entry));
}

void ClipDatabaseSpool::Impl::spool(const std::string& id, const std::string& bytes,
                                    IndexEntry entry) {
  std::lock_guard<std::mutex> lock(mutex);
  if (takes.count(id))
    throw std::invalid_argument("clip database spool: take '" + id + "' added twice");
  const std::uint64_t at = end;
  std::uint64_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n =
        ::pwrite(fd, bytes.data() + done, bytes.size() - done, static_cast<off_t>(at + done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write it", errno);
    done += static_cast<std::uint64_t>(n);
  }
  end += bytes.size();
  takes.emplace(id, Spooled{at, std::move(entry)});
}

std::vector<std::string> ClipDatabaseSpool::takeIds() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> ids;
  for (const auto& kv : impl_->takes) ids.push_back(kv.first);
  return ids;
}

std::uint64_t ClipDatabaseSpool::spooledBytes() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->end;
}

BakedTake ClipDatabaseSpool::read(const std::string& id) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto it = impl_->takes.find(id);
  if (it == impl_->takes.end())
    throw std::invalid_argument("clip database spool: no take '" + id + "'");
  const std::string bytes = impl_->read(it->second.at, it->second.entry.size);
  ByteReader r(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0, "spool",
               "take '" + id + "'");
  return readTake(r, it->second.entry.skeleton);
}

ClipDatabaseSpool::Database ClipDatabaseSpool::database(
    const std::vector<std::string>& ids, const std::vector<ClipPreference>& preferences,
    std::uint64_t tableDigest, const std::string& fileName) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<std::pair<std::string, const IndexEntry*>> named;
  Database out;
  for (const std::string& id : sorted) {
    const auto it = impl_->takes.find(id);
    if (it == impl_->takes.end())
      throw std::invalid_argument("clip database spool: no take '" + id + "'");
    named.emplace_back(id, &it->second.entry);
    out.blocks.push_back({it->second.at, it->second.entry.size});
  }
  Layout layout = layOut(named, preferences, impl_->lateralAxis, tableDigest);
  out.ref.file = fileName;
  out.ref.bytes = layout.fileBytes;
  out.ref.digest = layout.digest;
  out.header = std::move(layout.header);
  out.index = std::move(layout.index);
  return out;
}

void ClipDatabaseSpool::write(const Database& database, AtomicFile& file) const {
  file.write(database.header);
  constexpr std::uint64_t kChunk = 4u << 20;  // copied in pieces: memory stays flat
  for (const Database::Block& b : database.blocks) {
    for (std::uint64_t done = 0; done < b.size; done += kChunk) {
      const std::uint64_t n = std::min(kChunk, b.size - done);
      std::string bytes;
      {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        bytes = impl_->read(b.spoolOffset + done, n);
      }
      file.write(bytes);
    }
    file.write(std::string_view(kPadding.data(), padded8(b.size) - b.size));
  }
  file.write(database.index);
}

ClipDatabaseRef writeClipDatabase(const fs::path& path, const BakedClips& clips,
                                  std::uint64_t tableDigest) {
  const EncodedClipDatabase encoded =
      encodeClipDatabase(clips, tableDigest, path.filename().string());
  writeFileAtomic(path, encoded.bytes);
  return encoded.ref;
}

// --- the file ----------------------------------------------------------------------------------

// Read, not mapped: a mapped file rewritten in place (cp over it) while a synthesis reads it
// kills the reader with SIGBUS, unannounced. The header and the index are read once; a take's
// block when it is decoded, by pread from the descriptor opened first (a file renamed over the
// path leaves the one opened readable), with the file's size and modification time checked
// around every read: a file that changes under the reader is reported as such.
struct ClipDatabaseFile::Impl {
  fs::path path;
  int fd = -1;
  struct stat opened {};
  std::uint64_t bytes = 0;
  std::string owned;  ///< the whole database, when read from memory (fromBytes)
  std::uint64_t digest = 0, tableDigest = 0;
  std::uint32_t version = kClipDatabaseVersion;
  Axis lateralAxis = Axis::X;
  std::map<std::string, IndexEntry> index;
  std::vector<ClipPreference> preferences;

  ~Impl() {
    if (fd >= 0) ::close(fd);
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError(path.string(), 0, message);
  }
  [[noreturn]] void changed() const {
    fail(
        "changed while it was read (rewritten by another process?): run the command again "
        "once the clip database is written (`stepgraph analyze` replaces it as a whole)");
  }
  void checkUnchanged() const {
    struct stat now {};
    if (::fstat(fd, &now) != 0 || now.st_size != opened.st_size ||
        now.st_mtim.tv_sec != opened.st_mtim.tv_sec ||
        now.st_mtim.tv_nsec != opened.st_mtim.tv_nsec)
      changed();
  }
  /// The checksum of this file's format (byte-wise FNV-1a before format 3).
  std::uint64_t checksum(const unsigned char* data, std::uint64_t n) const {
    return version >= 3 ? clipChecksum64(data, static_cast<size_t>(n))
                        : fnv1a64(data, static_cast<size_t>(n));
  }
  /// Bytes [offset, offset + n) of the database: read into memory that is not zero-filled
  /// first (pread writes all of it), or, for a database in memory, where they are.
  struct Range {
    std::unique_ptr<unsigned char[]> held;
    const unsigned char* data = nullptr;
    std::uint64_t size = 0;
  };
  Range range(std::uint64_t offset, std::uint64_t n) const {
    if (offset > bytes || n > bytes - offset) fail("a range beyond the end of the file");
    Range out;
    out.size = n;
    if (fd < 0) {
      out.data = reinterpret_cast<const unsigned char*>(owned.data()) + offset;
      return out;
    }
    checkUnchanged();
    // new[] of a scalar type leaves the bytes uninitialised (make_unique would zero them).
    out.held.reset(new unsigned char[std::max<std::uint64_t>(n, 1)]);
    out.data = out.held.get();
    size_t got = 0;
    while (got < n) {
      const ssize_t k =
          ::pread(fd, out.held.get() + got, n - got, static_cast<off_t>(offset + got));
      if (k < 0) {
        if (errno == EINTR) continue;
        fail(std::string("read error: ") + std::strerror(errno));
      }
      if (k == 0) changed();  // shorter than when opened
      got += static_cast<size_t>(k);
    }
    checkUnchanged();
    return out;
  }
  /// A take's block, read and checked against its checksum; `entry` is set to its index entry.
  Range checkedBlock(const std::string& id, const IndexEntry*& entry) const {
    const auto it = index.find(id);
    if (it == index.end()) fail("holds no take '" + id + "'");
    entry = &it->second;
    Range block = range(entry->offset, entry->size);
    if (kVerifyChecksums && checksum(block.data, block.size) != entry->checksum) {
      fail("take '" + id +
           "': its block does not match its checksum (damaged: re-run "
           "`stepgraph analyze` to rebuild the clip database)");
    }
    return block;
  }
};

ClipDatabaseFile::ClipDatabaseFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ClipDatabaseFile::ClipDatabaseFile(ClipDatabaseFile&&) noexcept = default;
ClipDatabaseFile& ClipDatabaseFile::operator=(ClipDatabaseFile&&) noexcept = default;
ClipDatabaseFile::~ClipDatabaseFile() = default;

ClipDatabaseFile ClipDatabaseFile::open(const fs::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (impl->fd < 0)
    impl->fail(std::string("cannot open the clip database: ") + std::strerror(errno));
  if (::fstat(impl->fd, &impl->opened) != 0 || !S_ISREG(impl->opened.st_mode))
    impl->fail("expected a regular file (the clip database)");
  refuseKernelFile(impl->fd, path);
  if (impl->opened.st_size < static_cast<off_t>(kHeaderBytes)) {
    impl->fail("expected a clip database of at least " + std::to_string(kHeaderBytes) +
               " bytes, found " + std::to_string(impl->opened.st_size));
  }
  impl->bytes = static_cast<std::uint64_t>(impl->opened.st_size);
  return checked(std::move(impl));
}

ClipDatabaseFile ClipDatabaseFile::fromBytes(std::string bytes, const fs::path& name) {
  auto impl = std::make_unique<Impl>();
  impl->path = name;
  impl->owned = std::move(bytes);
  impl->bytes = impl->owned.size();
  if (impl->bytes < kHeaderBytes) {
    impl->fail("expected a clip database of at least " + std::to_string(kHeaderBytes) +
               " bytes, found " + std::to_string(impl->bytes));
  }
  return checked(std::move(impl));
}

ClipDatabaseFile ClipDatabaseFile::checked(std::unique_ptr<Impl> impl) {
  const fs::path& path = impl->path;
  const Impl::Range header = impl->range(0, kHeaderBytes);
  const unsigned char* h0 = header.data;
  ByteReader h(h0, kHeaderBytes, 0, path.string(), "header");
  if (std::memcmp(h.take(8, "magic"), kMagic, 8) != 0)
    impl->fail("not a stepgraph clip database (expected the magic \"SGCLIPDB\")");
  const std::uint32_t version = h.u32("version");
  if (version < kOldestClipDatabaseVersion || version > kClipDatabaseVersion) {
    impl->fail("clip database format " + std::to_string(version) + ", expected " +
               std::to_string(kOldestClipDatabaseVersion) + " to " +
               std::to_string(kClipDatabaseVersion) +
               (version > kClipDatabaseVersion
                    ? " (written by a newer stepgraph): use that version, or re-run `stepgraph "
                      "analyze` with this one to rebuild it"
                    : ": re-run `stepgraph analyze` to rebuild it"));
  }
  impl->version = version;
  if (h.u32("byte-order tag") != kByteOrderTag)
    impl->fail("written with another byte order: re-run `stepgraph analyze` on this machine");
  const std::uint64_t fileSize = h.u64("file size");
  if (fileSize != impl->bytes) {
    impl->fail("the header says " + std::to_string(fileSize) + " bytes, the file has " +
               std::to_string(impl->bytes) + " (truncated or appended to)");
  }
  const std::uint32_t takes = h.u32("take count");
  const std::uint32_t axis = h.u32("mirror axis");
  if (axis > 2) h.fail("a mirror axis 0, 1 or 2");
  impl->lateralAxis = static_cast<Axis>(axis);
  impl->tableDigest = h.u64("table digest");
  const std::uint64_t indexOffset = h.u64("index offset");
  const std::uint64_t indexSize = h.u64("index size");
  const std::uint64_t indexChecksum = h.u64("index checksum");
  const std::size_t digested = h.position();
  impl->digest = h.u64("digest");
  if (kVerifyChecksums && impl->checksum(h0, digested) != impl->digest)
    h.fail("a header matching its digest");
  if (indexOffset < kHeaderBytes || indexOffset > impl->bytes ||
      indexSize != impl->bytes - indexOffset)
    h.fail("an index between the blocks and the end of the file");
  // The index is read whole: it must fit what an input may be (a real one is a few KB per take).
  if (indexSize > limits().fileBytes) {
    throw ParseError(path.string(), 0,
                     "an index of " + std::to_string(indexSize) +
                         " bytes is more than an input "
                         "may be " +
                         limitHint("file_bytes"));
  }
  const Impl::Range indexBytes = impl->range(indexOffset, indexSize);
  const unsigned char* i0 = indexBytes.data;
  if (kVerifyChecksums && impl->checksum(i0, indexSize) != indexChecksum)
    h.fail("an index matching its checksum");

  ByteReader r(i0, indexSize, indexOffset, path.string(), "index");
  if (r.u32("index entry count") != takes) r.fail("as many index entries as takes");
  std::vector<std::string> order;  // take positions, as the preferences name them
  for (std::uint32_t i = 0; i < takes; ++i) {
    const std::string id = r.str("take id");
    IndexEntry e;
    e.offset = r.u64("block offset");
    e.size = r.u64("block size");
    e.checksum = r.u64("block checksum");
    e.skeleton = readSkeleton(r);
    if (e.offset < kHeaderBytes || e.offset % 8 != 0 || e.offset > indexOffset ||
        e.size > indexOffset - e.offset)
      r.fail("a block inside the file, before the index");
    if (!impl->index.emplace(id, e).second) r.fail("each take once (\"" + id + "\" twice)");
    order.push_back(id);
  }
  // Each preference: take position, mirrored flag, two frames, an action string, a flag.
  const std::uint32_t preferences = r.count(kMaxListItems, "clip preference count", 18);
  impl->preferences.reserve(preferences);
  for (std::uint32_t i = 0; i < preferences; ++i) {
    ClipPreference p;
    const std::uint32_t take = r.u32("take position");
    if (take >= order.size()) r.fail("a take position below " + std::to_string(order.size()));
    p.take.id = order[take];
    p.take.mirrored = r.u8("mirrored flag") != 0;
    p.startFrame = r.i32("clip start frame");
    p.endFrame = r.i32("clip end frame");
    p.action = r.str("clip action");
    p.traits.gaitStep = r.u8("gait step flag") != 0;
    p.traits.climbs = r.u8("climb flag") != 0;
    p.traits.travelVsFacingDeg = r.f64("travel against facing");
    p.traits.turnDeg = r.f64("turn");
    p.traits.trailingDownAtStart = r.u8("trailing contact flag") != 0;
    p.traits.stanceDownAtEnd = r.u8("stance contact flag") != 0;
    for (auto& end : p.traits.feet) {
      for (auto& foot : end) {
        for (double& v : foot) {
          v = r.f64("foot position");
          // Over the leg's length: a foot beyond ten legs from the pelvis is not a foot.
          if (!std::isfinite(v) || std::abs(v) > 10.0) r.fail("a foot within ten leg lengths");
        }
      }
    }
    p.traits.flightFrames = r.i32("flight frames");
    p.traits.flightGravityMps2 = r.f64("flight gravity");
    if (!std::isfinite(p.traits.travelVsFacingDeg) ||
        std::abs(p.traits.travelVsFacingDeg) > 180.0 || !std::isfinite(p.traits.turnDeg) ||
        std::abs(p.traits.turnDeg) > 180.0)
      r.fail("angles within +-180 degrees");
    if (p.traits.flightFrames < 0 || p.traits.flightFrames > p.endFrame - p.startFrame)
      r.fail("a flight inside its clip");
    if (std::isinf(p.traits.flightGravityMps2)) r.fail("a finite flight gravity (or NaN: none)");
    impl->preferences.push_back(std::move(p));
  }
  if (r.position() != r.size()) r.fail("the end of the index");
  return ClipDatabaseFile(std::move(impl));
}
const fs::path& ClipDatabaseFile::path() const {
  return impl_->path;
}

std::uint64_t ClipDatabaseFile::fileBytes() const {
  return impl_->bytes;
}

std::string ClipDatabaseFile::digest() const {
  return hex64(impl_->digest);
}

std::uint64_t ClipDatabaseFile::tableDigest() const {
  return impl_->tableDigest;
}

Axis ClipDatabaseFile::lateralAxis() const {
  return impl_->lateralAxis;
}

std::vector<std::string> ClipDatabaseFile::takeIds() const {
  std::vector<std::string> ids;
  for (const auto& kv : impl_->index) ids.push_back(kv.first);
  return ids;
}

bool ClipDatabaseFile::contains(const std::string& id) const {
  return impl_->index.count(id) > 0;
}

const Skeleton& ClipDatabaseFile::skeleton(const std::string& id) const {
  const auto it = impl_->index.find(id);
  if (it == impl_->index.end()) impl_->fail("holds no take '" + id + "'");
  return it->second.skeleton;
}

std::vector<ClipPreference> ClipDatabaseFile::preferences() const {
  return impl_->preferences;
}

BakedTake ClipDatabaseFile::read(const std::string& id) const {
  const IndexEntry* e = nullptr;
  const Impl::Range bytes = impl_->checkedBlock(id, e);
  ByteReader r(bytes.data, bytes.size, e->offset, impl_->path.string(), "take '" + id + "'");
  BakedTake take = readTake(r, e->skeleton);
  if (take.id != id) r.fail("the block of take '" + id + "', found '" + take.id + "'");
  return take;
}

ClipDatabaseFile::Block ClipDatabaseFile::block(const std::string& id) const {
  const IndexEntry* e = nullptr;
  const Impl::Range bytes = impl_->checkedBlock(id, e);
  ByteReader r(bytes.data, bytes.size, e->offset, impl_->path.string(), "take '" + id + "'");
  const std::string stored = r.str("take id");
  if (stored != id) r.fail("the block of take '" + id + "', found '" + stored + "'");
  Block out;
  out.bytes.assign(reinterpret_cast<const char*>(bytes.data), static_cast<size_t>(bytes.size));
  out.checksum =
      impl_->version == kClipDatabaseVersion ? e->checksum : clipChecksum64(bytes.data, bytes.size);
  return out;
}

std::uint32_t ClipDatabaseFile::version() const {
  return impl_->version;
}

}  // namespace stepgraph::io
