// takes.bin and shard.json (io/TakeRecords.h, io/ShardManifest.h): constructed records read
// back field for field (NaN included), and every damaged or inconsistent file refused with the
// file, the byte and what was expected, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "stepgraph/analytics/ClipDatabase.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/ShardManifest.h"
#include "stepgraph/io/TakeRecords.h"

namespace {

using namespace stepgraph;
using io::ParseError;
using io::TakeRecord;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TakeAnalysis copyOf(const std::string& id, bool mirrored) {
  TakeAnalysis t;
  t.take = {id, mirrored};
  t.participant = "p07";
  t.labels = {"walk", "run"};
  t.frameTimeS = 1.0 / 60.0;
  t.frameCount = 120;
  t.steps.contacts.left.assign(120, 1);
  t.steps.contacts.right.assign(120, 0);
  t.steps.contacts.floorHeightM = -0.0125;
  t.steps.contacts.leftIntervals = {{0, 59, 0.01}, {70, 119, 0.02}};
  t.steps.contacts.warnings = {"a warning"};
  for (int i = 0; i < 3; ++i) {
    Step s;
    s.index = i;
    s.foot = i % 2 ? Foot::Right : Foot::Left;
    s.startFrame = 30 * i;
    s.endFrame = 30 * i + 30;
    s.speedMps = 1.25 + i;
    s.actionClass = i == 2 ? ActionClass::Run : ActionClass::Walk;
    s.flight = i == 2;
    s.toRest = i == 0;
    t.steps.steps.push_back(s);
  }
  t.steps.rests = {{0, 10}};
  t.steps.flights = {{95, 99, 0.07}};
  GaitStep g;
  g.index = 1;
  g.partial = kGaitTakeStart | kGaitGap;
  g.stepLengthM = 0.71;  // the others stay NaN: not measured
  t.gait.steps = {g};
  t.gait.legLengthM = 0.9;
  t.phases = {{"walk", 0, 1}, {"run", 2, 2}};
  t.restlessPhases = {1};
  t.disagreements = {{2, 1, "run", ActionClass::Run, ActionClass::Walk, 0.5, true, "msg"}};
  TransitionWindow w;
  w.origin = "walk";
  w.target = "run";
  w.phase = 0;
  w.firstStep = 0;
  w.lastStep = 2;
  w.edgeKey.changeMps = kNaN;
  t.transitions = {w};
  t.anomalies = {{Anomaly::Kind::RootTeleport, 3, "teleport"}};
  t.notes = {"skipped 1 frame"};
  t.overrides = {{"contact.on_height_m", "0.08"}};
  t.labEvents.events.push_back({"LHS", Foot::Left, GaitEventKind::FootStrike, 12, 0.2});
  t.labEvents.strikes.medianMs = -4.5;
  AppliedContactEdit e;
  e.edit.kind = ContactEdit::Kind::Remove;
  e.edit.where = "takes[\"x\"].contacts[0]";
  e.stepsAfter = {0, 2};
  t.contactEdits = {e};
  t.annotationErrors = {{"takes[\"x\"]", "no such contact"}};
  return t;
}

TakeRecord loadedRecord(int job, const std::string& id) {
  TakeRecord r;
  r.job = job;
  r.id = id;
  TakeSource s;
  s.id = id;
  s.path = "/data/" + id;
  s.actions = {"walk", "run"};
  s.frameTimeS = 1.0 / 120.0;
  s.skipFrames = 1;
  s.up = UpDirection{Axis::Z, true};
  s.fileIds = {"2049:131075"};
  r.source = s;
  r.copies = {copyOf(id, false), copyOf(id, true)};
  ClipPreference p;
  p.take = {id, true};
  p.startFrame = 30;
  p.endFrame = 60;
  p.action = "walk";
  p.traits.feet[1][0][1] = 0.25;
  p.traits.flightGravityMps2 = kNaN;
  r.candidates = {p};
  return r;
}

std::vector<TakeRecord> constructed() {
  TakeRecord failed;
  failed.job = 1;
  failed.id = "b.bvh";
  failed.failure = io::LoadFailure{"/data/b.bvh", "no such file", 3};
  return {loadedRecord(0, "a.bvh"), failed, loadedRecord(4, "e.bvh")};
}

// The checksum a crafted file needs to get past it (the reader's other checks come next).
std::string withChecksum(std::string bytes) {
  bytes.resize(bytes.size() - 8);
  const std::uint64_t sum = fnv1a64(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes;
}

std::string refusal(const std::string& bytes, int planned = 5) {
  try {
    io::decodeTakeRecords(bytes, "shard-1/takes.bin", planned);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "shard-1/takes.bin");
    return e.message();
  }
  return "(read)";
}

TEST(TakeRecords, ReadBackFieldForField) {
  const std::string bytes = io::encodeTakeRecords(constructed());
  const std::vector<TakeRecord> back = io::decodeTakeRecords(bytes, "takes.bin", 5);
  ASSERT_EQ(back.size(), 3u);
  // What is read writes the same bytes: every field came back.
  EXPECT_TRUE(io::encodeTakeRecords(back) == bytes);
  const TakeAnalysis& t = back[2].copies[1];
  EXPECT_EQ(t.take.name(), "e.bvh#mirror");
  EXPECT_EQ(t.steps.steps[2].actionClass, ActionClass::Run);
  EXPECT_EQ(t.steps.steps[1].foot, Foot::Right);
  EXPECT_DOUBLE_EQ(t.steps.steps[1].speedMps, 2.25);
  EXPECT_EQ(t.steps.contacts.leftIntervals[1].last, 119);
  EXPECT_TRUE(std::isnan(t.gait.steps[0].speedMps));
  EXPECT_DOUBLE_EQ(t.gait.steps[0].stepLengthM, 0.71);
  EXPECT_EQ(t.gait.steps[0].partial, kGaitTakeStart | kGaitGap);
  EXPECT_TRUE(std::isnan(t.transitions[0].edgeKey.changeMps));
  EXPECT_EQ(t.disagreements[0].observed, ActionClass::Walk);
  EXPECT_EQ(t.overrides[0].second, "0.08");
  EXPECT_EQ(t.contactEdits[0].edit.kind, ContactEdit::Kind::Remove);
  EXPECT_EQ(t.labEvents.events[0].kind, GaitEventKind::FootStrike);
  EXPECT_EQ(back[2].source->up->axis, Axis::Z);
  EXPECT_TRUE(back[2].source->up->negative);
  EXPECT_EQ(*back[2].source->skipFrames, 1);
  EXPECT_FALSE(back[2].source->firstFrame.has_value());
  EXPECT_EQ(back[1].failure->line, 3);
  EXPECT_FALSE(back[1].source.has_value());
  EXPECT_DOUBLE_EQ(back[0].candidates[0].traits.feet[1][0][1], 0.25);
  EXPECT_TRUE(std::isnan(back[0].candidates[0].traits.flightGravityMps2));
}

TEST(TakeRecords, EveryTruncationAndFlippedByteIsRefused) {
  const std::string bytes = io::encodeTakeRecords(constructed());
  for (size_t n = 0; n < bytes.size(); ++n)
    EXPECT_NE(refusal(bytes.substr(0, n)), "(read)") << n << " bytes";
  for (size_t at = 0; at < bytes.size(); at += 7) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x40);
    EXPECT_NE(refusal(damaged), "(read)") << "byte " << at;
  }
  // Past the checksum, the reader meets every byte too: truncations with a fresh checksum.
  for (size_t n = 24; n < bytes.size() - 8; n += 3) {
    std::string cut = bytes.substr(0, n);
    cut.append(8, '\0');
    EXPECT_NE(refusal(withChecksum(cut)), "(read)") << n << " bytes";
  }
}

TEST(TakeRecords, RecordsWhoseIndicesLeaveTheirTakeAreRefused) {
  auto craft = [](auto edit) {
    std::vector<TakeRecord> records = constructed();
    edit(records);
    return refusal(io::encodeTakeRecords(records));
  };
  EXPECT_NE(craft([](auto& r) { r[0].copies[0].phases[1].lastStep = 3; }).find("phases within"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) {
              r[0].copies[1].transitions[0].lastStep = 9;
            }).find("transition windows within"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) {
              r[0].copies[0].transitions[0].keyStepIndex = 0;
            }).find("not yet aligned"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) {
              r[0].copies[0].steps.steps[2].endFrame = 121;
            }).find("steps within the take's 120 frames"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) {
              r[0].copies[0].steps.contacts.right.pop_back();
            }).find("one contact flag per frame"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) { r[0].copies[0].disagreements[0].phase = 2; }).find("disagreements"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) { r[2].job = 5; }).find("a take index 0..4, found 5"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) { r[1].source = r[0].source; }).find("either"), std::string::npos);
  EXPECT_NE(craft([](auto& r) {
              std::swap(r[0].copies[0], r[0].copies[1]);
            }).find("then its mirrored copy"),
            std::string::npos);
  EXPECT_NE(craft([](auto& r) { r[0].candidates[0].take.id = "e.bvh"; }).find("own steps"),
            std::string::npos);
  // A flag or an enumerated value out of range.
  std::string bytes = io::encodeTakeRecords(constructed());
  EXPECT_NE(refusal(bytes, 4).find("a take index 0..3, found 4"), std::string::npos);
  const size_t version = 8;
  bytes[version] = 9;
  EXPECT_NE(refusal(withChecksum(bytes)).find("format version 1, found 9"), std::string::npos);
  EXPECT_NE(refusal("SGCLIPDB and more bytes than that").find("SGTAKES1"), std::string::npos);
}

io::ShardManifest manifest() {
  io::ShardManifest m;
  m.index = 1;
  m.count = 3;
  m.fingerprint = std::string(64, 'a');
  m.softwareVersion = "0.1.0";
  m.input = "mocap/MANIFEST.tsv";
  m.configJson = R"({"schema": "stepgraph.config/1", "analysis": {"mirror": true}})";
  m.annotationsPath = "mocap/annotations.json";
  m.annotationsSha256 = std::string(64, 'b');
  m.up = "+z";
  m.plannedTakes = 7;
  m.takes = {1, 4};
  m.root = "/data/mocap";
  m.manifest = "mocap/MANIFEST.tsv";
  m.planFailures = {{"mocap/MANIFEST.tsv", "bad row", 12}};
  m.ignoredRows = 2;
  m.seconds = 1.5;
  return m;
}

TEST(ShardManifest, ReadsBackWhatItWrites) {
  const io::ShardManifest m =
      io::shardManifestFromJson(io::shardManifestToJson(manifest()), "shard.json");
  EXPECT_EQ(m.index, 1);
  EXPECT_EQ(m.count, 3);
  EXPECT_EQ(m.takes, (std::vector<int>{1, 4}));
  EXPECT_EQ(m.annotationsSha256, std::string(64, 'b'));
  EXPECT_EQ(m.up, "+z");
  ASSERT_EQ(m.planFailures.size(), 1u);
  EXPECT_EQ(m.planFailures[0].line, 12);
  EXPECT_EQ(io::shardManifestToJson(m), io::shardManifestToJson(manifest()));
}

TEST(ShardManifest, RefusesWhatNoShardWrites) {
  auto refused = [](io::ShardManifest m, const std::string& says) {
    try {
      io::shardManifestFromJson(io::shardManifestToJson(m), "s/shard.json");
      ADD_FAILURE() << "read: " << says;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "s/shard.json");
      EXPECT_NE(e.message().find(says), std::string::npos) << e.message();
    }
  };
  io::ShardManifest m = manifest();
  m.index = 3;
  refused(m, "\"shard\": expected a whole number 0..2");
  m = manifest();
  m.count = 0;
  refused(m, "\"of\": expected a whole number 1..");
  m = manifest();
  m.takes = {7};
  refused(m, "\"takes\": expected plan indices 0..6");
  const std::string text = io::shardManifestToJson(manifest());
  auto refusedText = [](const std::string& t, const std::string& says) {
    try {
      io::shardManifestFromJson(t, "s/shard.json");
      ADD_FAILURE() << "read: " << says;
    } catch (const ParseError& e) {
      EXPECT_NE(e.message().find(says), std::string::npos) << e.message();
    }
  };
  std::string other = text;
  other.replace(other.find("stepgraph.shard/1"), 17, "stepgraph.table/1");
  refusedText(other, "\"schema\": expected \"stepgraph.shard/1\"");
  std::string missing = text;
  missing.replace(missing.find("\"fingerprint\""), 13, "\"fingerprinx\"");
  refusedText(missing, "\"fingerprint\": expected the key");
  refusedText("[1, 2]", "expected a JSON object");
  refusedText(text.substr(0, text.size() / 2), "not valid JSON");
}

}  // namespace
