// takes.bin (TakeRecords.h): one field list per type, walked by the writer and by the reader
// alike (`fields`), so that the two cannot disagree on the order of a field.
#include "stepgraph/io/TakeRecords.h"

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

namespace {

constexpr char kMagic[8] = {'S', 'G', 'T', 'A', 'K', 'E', 'S', '1'};

// Fuzz builds skip the checksum (as clips.bin's reader does): random bytes never match it, and
// the decoder behind it must survive any bytes too.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kVerifyChecksum = false;
#else
constexpr bool kVerifyChecksum = true;
#endif

// A field added to one of these types must be added to its field list below (and
// kTakeRecordsVersion raised), or merged shards would silently lose it: the sizes catch that
// (on the build the project is checked on: libstdc++, 64-bit).
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(Step) == 144, "Step changed: update fields(Step)");
static_assert(sizeof(GaitStep) == 160, "GaitStep changed: update fields(GaitStep)");
static_assert(sizeof(TakeAnalysis) == 1096, "TakeAnalysis changed: update fields(TakeAnalysis)");
static_assert(sizeof(FootContacts) == 240, "FootContacts changed: update fields(FootContacts)");
static_assert(sizeof(TransitionWindow) == 184,
              "TransitionWindow changed: update fields(TransitionWindow)");
static_assert(sizeof(TakeSource) == 240, "TakeSource changed: update fields(TakeSource)");
static_assert(sizeof(ClipTraits) == 112, "ClipTraits changed: update fields(ClipTraits)");
#endif

// The largest value of each enum stored (the reader refuses anything above it).
template <typename E>
constexpr unsigned enumLast();
template <>
constexpr unsigned enumLast<Foot>() {
  return static_cast<unsigned>(Foot::Right);
}
template <>
constexpr unsigned enumLast<ActionClass>() {
  return static_cast<unsigned>(ActionClass::Unknown);
}
template <>
constexpr unsigned enumLast<ContactEdit::Kind>() {
  return static_cast<unsigned>(ContactEdit::Kind::Remove);
}
template <>
constexpr unsigned enumLast<GaitEventKind>() {
  return static_cast<unsigned>(GaitEventKind::FootOff);
}
template <>
constexpr unsigned enumLast<Anomaly::Kind>() {
  return static_cast<unsigned>(Anomaly::Kind::RootTeleport);
}
template <>
constexpr unsigned enumLast<Axis>() {
  return static_cast<unsigned>(Axis::Z);
}

// --- the field lists ---------------------------------------------------------------------------

template <typename A>
void fields(A& a, TakeRef& v) {
  a(v.id, v.mirrored);
}
template <typename A>
void fields(A& a, UpDirection& v) {
  a(v.axis, v.negative);
}
template <typename A>
void fields(A& a, TakeSource& v) {
  a(v.id, v.path, v.participant, v.actions, v.frameTimeS, v.skipFrames, v.unitScaleM, v.firstFrame,
    v.lastFrame, v.repetition, v.up, v.fileIds);
}
template <typename A>
void fields(A& a, LoadFailure& v) {
  a(v.file, v.message, v.line);
}
template <typename A>
void fields(A& a, ContactInterval& v) {
  a(v.first, v.last, v.levelM);
}
template <typename A>
void fields(A& a, FootContacts& v) {
  a(v.left, v.right, v.floorHeightM, v.supportHeightM, v.leftAnkle, v.leftToe, v.rightAnkle,
    v.rightToe, v.leftIntervals, v.rightIntervals, v.brushes, v.leftHeightM, v.rightHeightM,
    v.warnings);
}
template <typename A>
void fields(A& a, Step& v) {
  a(v.index, v.foot, v.startFrame, v.endFrame, v.startS, v.endS, v.durationS, v.lengthM, v.speedMps,
    v.strikeSpeedMps, v.rootRiseM, v.flight, v.doubleSupportRatio, v.actionClass, v.endFoot,
    v.fromRest, v.toRest, v.bilateralStrike, v.bilateralEnd, v.flightS, v.rootApexRiseM,
    v.strikeLevelM, v.supportRiseM, v.stairRootRiseM, v.edited);
}
template <typename A>
void fields(A& a, FlightPhase& v) {
  a(v.first, v.last, v.durationS);
}
template <typename A>
void fields(A& a, RestInterval& v) {
  a(v.first, v.last);
}
template <typename A>
void fields(A& a, TakeSteps& v) {
  a(v.contacts, v.steps, v.cadenceStepsPerS, v.flights, v.rests, v.rootJoint, v.warnings);
}
template <typename A>
void fields(A& a, ContactEdit& v) {
  a(v.kind, v.foot, v.onFrame, v.offFrame, v.atFrame, v.where);
}
template <typename A>
void fields(A& a, AppliedContactEdit& v) {
  a(v.edit, v.foot, v.firstFrame, v.lastFrame, v.replaced, v.stepsBefore, v.stepsAfter);
}
template <typename A>
void fields(A& a, AnnotationError& v) {
  a(v.where, v.message);
}
template <typename A>
void fields(A& a, SourceFrames& v) {
  a(v.firstFileFrame, v.loadedFrameCount, v.fileFrameTimeS, v.analysisFrameCount,
    v.analysisFrameTimeS);
}
template <typename A>
void fields(A& a, EventOffset& v) {
  a(v.label, v.foot, v.kind, v.fileFrame, v.eventS, v.inTake, v.matched, v.detectedS, v.offsetMs,
    v.offsetFrames);
}
template <typename A>
void fields(A& a, EventOffsetSummary& v) {
  a(v.events, v.matched, v.medianAbsMs, v.maxAbsMs, v.medianMs, v.medianAbsFrames, v.maxAbsFrames);
}
template <typename A>
void fields(A& a, EventComparison& v) {
  a(v.fileFrameTimeS, v.analysisFrameTimeS, v.events, v.strikes, v.offs, v.all);
}
template <typename A>
void fields(A& a, GaitStep& v) {
  a(v.index, v.startFrame, v.endFrame, v.startS, v.endS, v.foot, v.leadingFoot, v.partial,
    v.stepTimeS, v.cadenceStepsPerMin, v.stepLengthM, v.stepWidthM, v.speedMps, v.pelvisSpeedMps,
    v.flightS, v.strideTimeS, v.strideLengthM, v.stanceS, v.swingS, v.doubleSupportS, v.stancePct,
    v.swingPct, v.doubleSupportPct);
}
template <typename A>
void fields(A& a, TakeGait& v) {
  a(v.frameTimeS, v.legLengthM, v.steps);
}
template <typename A>
void fields(A& a, PhaseSpan& v) {
  a(v.action, v.firstStep, v.lastStep);
}
template <typename A>
void fields(A& a, PhaseDisagreement& v) {
  a(v.step, v.phase, v.label, v.expected, v.observed, v.cost, v.major, v.message);
}
template <typename A>
void fields(A& a, EdgeKey& v) {
  a(v.atEdge, v.levelled, v.changeMps);
}
template <typename A>
void fields(A& a, TransitionWindow& v) {
  a(v.origin, v.target, v.phase, v.firstStep, v.lastStep, v.keyStepIndex, v.edgeKey, v.leftOut,
    v.alignedIndex, v.kept, v.notMeasured);
}
template <typename A>
void fields(A& a, Anomaly& v) {
  a(v.kind, v.frame, v.message);
}
template <typename A>
void fields(A& a, TakeAnalysis& v) {
  a(v.take, v.sourceIndex, v.participant, v.labels, v.labelsFromClassification,
    v.labelsFromAnnotations, v.excluded, v.excludeReason, v.contactEdits, v.annotationErrors,
    v.stepsWithoutEdits, v.sourceFrames, v.frameTimeS, v.frameCount, v.failed, v.error,
    v.markerTake, v.markerSet, v.labEvents, v.steps, v.gait, v.phases, v.restlessPhases,
    v.disagreements, v.transitions, v.anomalies, v.firstFileFrame, v.notes, v.warnings,
    v.overrides);
}
template <typename A>
void fields(A& a, ClipTraits& v) {
  a(v.gaitStep, v.climbs, v.travelVsFacingDeg, v.turnDeg, v.trailingDownAtStart, v.stanceDownAtEnd);
  for (auto& end : v.feet)
    for (auto& foot : end)
      for (double& x : foot) a(x);
  a(v.flightFrames, v.flightGravityMps2);
}
template <typename A>
void fields(A& a, ClipPreference& v) {
  a(v.take, v.startFrame, v.endFrame, v.action, v.traits);
}
template <typename A>
void fields(A& a, TakeRecord& v) {
  a(v.job, v.id, v.source, v.failure, v.copies, v.candidates);
}

// --- writing -----------------------------------------------------------------------------------

class Writer {
 public:
  template <typename... T>
  void operator()(const T&... values) {
    (item(values), ...);
  }
  std::string& bytes() { return bytes_; }

 private:
  void raw(const void* data, std::size_t n) {
    if (n > 0) bytes_.append(static_cast<const char*>(data), n);
  }
  void count(std::size_t n) {
    const auto v = static_cast<std::uint32_t>(n);
    raw(&v, sizeof v);
  }
  void item(bool v) { bytes_.push_back(v ? '\1' : '\0'); }
  void item(unsigned char v) { bytes_.push_back(static_cast<char>(v)); }
  void item(int v) {
    const auto x = static_cast<std::int32_t>(v);
    raw(&x, sizeof x);
  }
  void item(unsigned v) {
    const auto x = static_cast<std::uint32_t>(v);
    raw(&x, sizeof x);
  }
  void item(double v) { raw(&v, sizeof v); }
  void item(const std::string& s) {
    count(s.size());
    raw(s.data(), s.size());
  }
  void item(const std::vector<unsigned char>& v) {
    count(v.size());
    raw(v.data(), v.size());
  }
  void item(const std::vector<double>& v) {
    count(v.size());
    raw(v.data(), v.size() * sizeof(double));
  }
  template <typename T>
  void item(const std::vector<T>& v) {
    count(v.size());
    for (const T& x : v) item(x);
  }
  template <typename T>
  void item(const std::optional<T>& v) {
    item(v.has_value());
    if (v) item(*v);
  }
  template <typename X, typename Y>
  void item(const std::pair<X, Y>& v) {
    item(v.first);
    item(v.second);
  }
  template <typename T>
  void item(const T& v) {
    if constexpr (std::is_enum_v<T>) {
      bytes_.push_back(static_cast<char>(static_cast<unsigned>(v)));
    } else {
      // The field lists take mutable references (the reader fills them); the writer only reads.
      fields(*this, const_cast<T&>(v));
    }
  }
  std::string bytes_;
};

// --- reading -----------------------------------------------------------------------------------

class Reader {
 public:
  Reader(std::string_view bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

  template <typename... T>
  void operator()(T&... values) {
    (item(values), ...);
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw ParseError(file_, 0,
                     "byte " + std::to_string(pos_) + ": expected " + expected +
                         " (the shard's take records are damaged: run its `stepgraph analyze "
                         "--shard` again)");
  }
  const char* take(std::size_t n, const char* what) {
    if (n > bytes_.size() - pos_) fail(std::string(what) + ", found the end of the file");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::uint32_t u32(const char* what) {
    std::uint32_t v;
    std::memcpy(&v, take(sizeof v, what), sizeof v);
    return v;
  }
  std::size_t position() const { return pos_; }

 private:
  // A count of items, each at least `itemBytes` long: checked against the bytes left before
  // anything is allocated for them.
  std::size_t count(std::size_t itemBytes) {
    const std::uint32_t n = u32("a count");
    if (static_cast<std::uint64_t>(n) * itemBytes > bytes_.size() - pos_)
      fail("a count the file can hold, found " + std::to_string(n));
    return n;
  }
  void item(bool& v) {
    const unsigned char c = static_cast<unsigned char>(*take(1, "a flag"));
    if (c > 1) fail("a flag 0 or 1, found " + std::to_string(c));
    v = c == 1;
  }
  void item(unsigned char& v) { v = static_cast<unsigned char>(*take(1, "a byte")); }
  void item(int& v) {
    std::int32_t x;
    std::memcpy(&x, take(sizeof x, "an integer"), sizeof x);
    v = x;
  }
  void item(unsigned& v) { v = u32("an integer"); }
  void item(double& v) { std::memcpy(&v, take(sizeof v, "a number"), sizeof v); }
  void item(std::string& s) {
    const std::size_t n = count(1);
    s.assign(take(n, "text"), n);
  }
  void item(std::vector<unsigned char>& v) {
    const std::size_t n = count(1);
    const char* p = take(n, "flags");
    v.assign(reinterpret_cast<const unsigned char*>(p),
             reinterpret_cast<const unsigned char*>(p) + n);
  }
  void item(std::vector<double>& v) {
    const std::size_t n = count(sizeof(double));
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(double), "numbers"), n * sizeof(double));
  }
  template <typename T>
  void item(std::vector<T>& v) {
    // Items are appended as they are read, not allocated from the count: a count the bytes
    // cannot hold fails at the end of the file, with at most the file's worth allocated.
    const std::size_t n = count(1);
    v.clear();
    for (std::size_t i = 0; i < n; ++i) item(v.emplace_back());
  }
  template <typename T>
  void item(std::optional<T>& v) {
    bool present = false;
    item(present);
    v.reset();
    if (present) item(v.emplace());
  }
  template <typename X, typename Y>
  void item(std::pair<X, Y>& v) {
    item(v.first);
    item(v.second);
  }
  template <typename T>
  void item(T& v) {
    if constexpr (std::is_enum_v<T>) {
      const unsigned c = static_cast<unsigned char>(*take(1, "an enumerated value"));
      if (c > enumLast<T>()) fail("a value 0.." + std::to_string(enumLast<T>()));
      v = static_cast<T>(c);
    } else {
      fields(*this, v);
    }
  }

  std::string_view bytes_;
  std::string file_;
  std::size_t pos_ = 0;
};

// --- what the assembly and the outputs index ---------------------------------------------------

bool within(int first, int last, int size) {
  return first >= 0 && first <= last && last < size;
}

// A copy whose indices point outside its own steps, phases or frames would make the assembly or
// a writer read past a vector: refused here, naming the record.
void checkCopy(const TakeAnalysis& t, const std::string& where, Reader& r) {
  auto fail = [&](const std::string& what) { r.fail(where + ": " + what); };
  const int steps = static_cast<int>(t.steps.steps.size());
  const int phases = static_cast<int>(t.phases.size());
  if (t.frameCount < 0) fail("a frame count >= 0");
  for (const PhaseSpan& p : t.phases) {
    if (!p.empty() && !within(p.firstStep, p.lastStep, steps))
      fail("phases within the take's " + std::to_string(steps) + " steps");
  }
  for (const TransitionWindow& w : t.transitions) {
    if (!w.empty() && !within(w.firstStep, w.lastStep, steps))
      fail("transition windows within the take's " + std::to_string(steps) + " steps");
    if (w.keyStepIndex != -1 || !w.alignedIndex.empty() || !w.kept.empty())
      fail("transition windows not yet aligned (the assembly aligns them)");
    if (w.phase < 0 || w.phase >= phases) fail("a transition's phase among the take's phases");
  }
  for (int p : t.restlessPhases) {
    if (p < 0 || p >= phases) fail("rest phases among the take's phases");
  }
  for (const PhaseDisagreement& d : t.disagreements) {
    if (d.step < 0 || d.step >= steps || d.phase < 0 || d.phase >= phases)
      fail("disagreements on the take's steps and phases");
  }
  for (const AppliedContactEdit& e : t.contactEdits) {
    for (int s : e.stepsAfter) {
      if (s < 0 || s >= steps) fail("edited steps among the take's steps");
    }
  }
  for (const Step& s : t.steps.steps) {
    if (s.startFrame < 0 || s.startFrame > s.endFrame || s.endFrame > t.frameCount)
      fail("steps within the take's " + std::to_string(t.frameCount) + " frames");
  }
  const FootContacts& c = t.steps.contacts;
  for (const auto* flags : {&c.left, &c.right}) {
    if (!flags->empty() && static_cast<int>(flags->size()) != t.frameCount)
      fail("one contact flag per frame");
  }
  for (const auto* list : {&c.leftIntervals, &c.rightIntervals, &c.brushes}) {
    for (const ContactInterval& i : *list) {
      if (!within(i.first, i.last, t.frameCount))
        fail("contacts within the take's " + std::to_string(t.frameCount) + " frames");
    }
  }
}

void checkRecord(const TakeRecord& record, int plannedTakes, Reader& r) {
  const std::string where = "record of take " + std::to_string(record.job);
  if (record.job < 0 || record.job >= plannedTakes)
    r.fail("a take index 0.." + std::to_string(plannedTakes - 1) + ", found " +
           std::to_string(record.job));
  if (record.source.has_value() == record.failure.has_value())
    r.fail(where + ": either a loaded take's source or a failure");
  if (record.failure && (!record.copies.empty() || !record.candidates.empty()))
    r.fail(where + ": no analysis for a take that failed");
  if (!record.source) return;
  if (record.source->id != record.id) r.fail(where + ": the source of the take planned");
  if (record.copies.empty() || record.copies.size() > 2)
    r.fail(where + ": the take and at most its mirrored copy");
  for (size_t i = 0; i < record.copies.size(); ++i) {
    const TakeAnalysis& t = record.copies[i];
    if (t.take.id != record.source->id || t.take.mirrored != (i == 1))
      r.fail(where + ": the take, then its mirrored copy, under the take's id");
    checkCopy(t, where, r);
  }
  for (const ClipPreference& p : record.candidates) {
    if (p.take.id != record.source->id) r.fail(where + ": clip traits of the take's own steps");
  }
}

}  // namespace

std::string encodeTakeRecords(const std::vector<TakeRecord>& records) {
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w(kTakeRecordsVersion);
  w(static_cast<unsigned>(records.size()));
  for (const TakeRecord& r : records) w(r);
  const std::uint64_t checksum = fnv1a64(w.bytes().data(), w.bytes().size());
  w.bytes().append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  return std::move(w.bytes());
}

std::vector<TakeRecord> decodeTakeRecords(std::string_view bytes, const std::string& file,
                                          int plannedTakes) {
  Reader r(bytes, file);
  if (bytes.size() < sizeof kMagic + 16 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    r.fail("the take records of an `analyze --shard` folder (\"SGTAKES1\")");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  if (kVerifyChecksum && fnv1a64(bytes.data(), bytes.size() - sizeof stored) != stored)
    throw ParseError(file, 0,
                     "checksum mismatch: the shard's take records are damaged (run its "
                     "`stepgraph analyze --shard` again)");
  Reader body(bytes.substr(0, bytes.size() - sizeof stored), file);
  body.take(sizeof kMagic, "the magic");
  const std::uint32_t version = body.u32("the format version");
  if (version != kTakeRecordsVersion)
    body.fail("format version " + std::to_string(kTakeRecordsVersion) + ", found " +
              std::to_string(version) + " (written by another stepgraph: run the shards again)");
  const std::uint32_t n = body.u32("the record count");
  std::vector<TakeRecord> records;
  for (std::uint32_t i = 0; i < n; ++i) {
    TakeRecord record;
    body(record);
    checkRecord(record, plannedTakes, body);
    records.push_back(std::move(record));
  }
  if (body.position() != bytes.size() - sizeof stored) body.fail("the end of the records");
  return records;
}

}  // namespace stepgraph::io
