// clips.bin on constructed takes: what is written reads back bit for bit (joints that never
// move stored once, mirrored contacts, preferences, skeletons from the index), and every kind
// of damage (truncation, another format, a flipped byte in the header, the index or a block)
// is a ParseError naming the file, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "TestData.h"
#include "stepgraph/analytics/Mirror.h"
#include "stepgraph/analytics/SynthesisRequest.h"
#include "stepgraph/io/ClipDatabaseFile.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

namespace fs = std::filesystem;

// A three-joint chain: a root that travels and turns, a knee that bends, a toe end site that
// never changes (stored once).
BakedTake constructedTake(const std::string& id, int frames, bool withMirror) {
  Skeleton s;
  Joint root;
  root.name = "Hips";
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  s.addJoint(root);
  Joint knee;
  knee.name = "LeftKnee";
  knee.parent = 0;
  knee.restOffsetM = {0.1, -0.45, 0.0};
  knee.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  s.addJoint(knee);
  Joint toe;
  toe.name = "LeftToe_End";
  toe.parent = 1;
  toe.restOffsetM = {0.0, -0.4, 0.12};
  toe.isEndSite = true;
  s.addJoint(toe);
  BakedTake take;
  take.id = id;
  take.prepared = Motion(s, 1.0 / 60.0, frames);
  take.prepared.source().path = "/data/" + id;
  take.prepared.source().format = "bvh";
  take.prepared.source().notes = {"file frame 0 skipped: synthetic T-pose"};
  for (int f = 0; f < frames; ++f) {
    take.prepared.localTranslationM(f, 0) = {0.02 * f, 0.9 + 0.01 * std::sin(f), 1e-13 * f};
    take.prepared.localRotation(f, 0) =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * f, Eigen::Vector3d::UnitY()));
    take.prepared.localRotation(f, 1) =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * std::sin(0.2 * f), Eigen::Vector3d::UnitX()));
    take.prepared.localTranslationM(f, 1) = s.joint(1).restOffsetM;
    take.prepared.localTranslationM(f, 2) = s.joint(2).restOffsetM;
  }
  take.original.left.assign(static_cast<size_t>(frames), 0);
  take.original.right.assign(static_cast<size_t>(frames), 1);
  take.original.supportHeightM.assign(static_cast<size_t>(frames), 0.02);
  take.original.floorHeightM = 0.02;
  if (withMirror) {
    take.mirrored = take.original;
    take.mirrored->left.swap(take.mirrored->right);
    take.mirrored->supportHeightM.clear();
  }
  return take;
}

BakedClips sampleClips() {
  BakedClips clips;
  clips.lateralAxis = Axis::X;
  clips.takes.push_back(constructedTake("a/walk.bvh", 40, true));
  clips.takes.push_back(constructedTake("b/run.bvh", 25, false));
  // Named rather than braced temporaries: GCC 12 -O2 reports the latter's strings as
  // maybe-uninitialized (a false positive that -Werror turns into a build failure).
  ClipPreference walk;
  walk.take = TakeRef{"a/walk.bvh", true};
  walk.startFrame = 3;
  walk.endFrame = 20;
  walk.action = "walk";
  walk.traits.travelVsFacingDeg = -12.5;
  walk.traits.turnDeg = 3.25;
  walk.traits.trailingDownAtStart = true;
  walk.traits.feet[1][0][1] = 0.125;
  walk.traits.flightFrames = 0;
  ClipPreference run;
  run.take = TakeRef{"b/run.bvh", false};
  run.startFrame = 5;
  run.endFrame = 15;
  run.action = "run";
  run.traits.gaitStep = false;
  run.traits.flightFrames = 4;
  run.traits.flightGravityMps2 = 9.5;
  clips.preferences.push_back(walk);
  clips.preferences.push_back(run);
  return clips;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

void expectSameMotion(const Motion& a, const Motion& b) {
  ASSERT_EQ(a.frameCount(), b.frameCount());
  ASSERT_EQ(a.jointCount(), b.jointCount());
  EXPECT_EQ(a.frameTimeS(), b.frameTimeS());
  EXPECT_EQ(a.upAxis(), b.upAxis());
  for (int j = 0; j < a.jointCount(); ++j) {
    EXPECT_EQ(a.skeleton().joint(j).name, b.skeleton().joint(j).name);
    EXPECT_EQ(a.skeleton().joint(j).parent, b.skeleton().joint(j).parent);
    EXPECT_EQ(a.skeleton().joint(j).restOffsetM, b.skeleton().joint(j).restOffsetM);
    EXPECT_EQ(a.skeleton().joint(j).channels, b.skeleton().joint(j).channels);
    EXPECT_EQ(a.skeleton().joint(j).isEndSite, b.skeleton().joint(j).isEndSite);
    for (int f = 0; f < a.frameCount(); ++f) {
      ASSERT_EQ(a.localRotation(f, j).coeffs(), b.localRotation(f, j).coeffs()) << f << " " << j;
      ASSERT_EQ(a.localTranslationM(f, j), b.localTranslationM(f, j)) << f << " " << j;
    }
  }
}

TEST(ClipDatabaseFile, RoundTripIsBitExact) {
  const fs::path path = test::tempDir() / "clips.bin";
  const BakedClips clips = sampleClips();
  const ClipDatabaseRef ref = writeClipDatabase(path, clips, 0x1234abcdull);
  EXPECT_EQ(ref.file, "clips.bin");
  EXPECT_EQ(ref.bytes, fs::file_size(path));
  EXPECT_EQ(ref.digest.size(), 16u);

  const ClipDatabaseFile file = ClipDatabaseFile::open(path);
  EXPECT_EQ(file.digest(), ref.digest);
  EXPECT_EQ(file.tableDigest(), 0x1234abcdull);
  EXPECT_EQ(file.lateralAxis(), Axis::X);
  EXPECT_EQ(file.takeIds(), (std::vector<std::string>{"a/walk.bvh", "b/run.bvh"}));
  for (const BakedTake& want : clips.takes) {
    SCOPED_TRACE(want.id);
    const BakedTake got = file.read(want.id);
    EXPECT_EQ(got.id, want.id);
    expectSameMotion(got.prepared, want.prepared);
    EXPECT_EQ(got.prepared.source().path, want.prepared.source().path);
    EXPECT_EQ(got.prepared.source().notes, want.prepared.source().notes);
    EXPECT_EQ(got.original.left, want.original.left);
    EXPECT_EQ(got.original.right, want.original.right);
    EXPECT_EQ(got.original.supportHeightM, want.original.supportHeightM);
    EXPECT_EQ(got.original.floorHeightM, want.original.floorHeightM);
    ASSERT_EQ(got.mirrored.has_value(), want.mirrored.has_value());
    if (got.mirrored) {
      EXPECT_EQ(got.mirrored->left, want.mirrored->left);
    }
    EXPECT_EQ(file.skeleton(want.id).jointCount(), 3);
  }
  const std::vector<ClipPreference> prefs = file.preferences();
  ASSERT_EQ(prefs.size(), 2u);
  EXPECT_EQ(prefs[0].take, (TakeRef{"a/walk.bvh", true}));
  EXPECT_EQ(prefs[0].startFrame, 3);
  EXPECT_EQ(prefs[0].action, "walk");
  // Every trait round-trips exactly (the ranking reads them instead of decoding the take).
  EXPECT_TRUE(prefs[0].traits.preferred());
  EXPECT_EQ(prefs[0].traits.travelVsFacingDeg, -12.5);
  EXPECT_EQ(prefs[0].traits.turnDeg, 3.25);
  EXPECT_TRUE(prefs[0].traits.trailingDownAtStart);
  EXPECT_FALSE(prefs[0].traits.stanceDownAtEnd);
  EXPECT_EQ(prefs[0].traits.feet[1][0][1], 0.125);
  EXPECT_TRUE(std::isnan(prefs[0].traits.flightGravityMps2));
  EXPECT_FALSE(prefs[1].traits.preferred());
  EXPECT_EQ(prefs[1].traits.flightFrames, 4);
  EXPECT_EQ(prefs[1].traits.flightGravityMps2, 9.5);
  EXPECT_THROW(file.read("c/absent.bvh"), ParseError);
}

TEST(ClipDatabaseFile, JointsThatNeverMoveAreStoredOnce) {
  const fs::path dir = test::tempDir();
  BakedClips one;
  one.takes.push_back(constructedTake("t", 100, false));
  BakedClips twice;
  twice.takes.push_back(constructedTake("t", 200, false));
  writeClipDatabase(dir / "100.bin", one, 0);
  writeClipDatabase(dir / "200.bin", twice, 0);
  // 100 more frames cost the root's translation and rotation and the knee's rotation
  // (3 + 4 + 4 doubles a frame), the toe and the knee's translation nothing, plus two contact
  // flags and a support level per frame.
  const auto extra = static_cast<double>(fs::file_size(dir / "200.bin")) -
                     static_cast<double>(fs::file_size(dir / "100.bin"));
  EXPECT_NEAR(extra, 100.0 * (11 * 8 + 2 + 8), 16.0);
}

TEST(ClipDatabaseFile, TheMirroredCopyIsTheAnalysisMirror) {
  const BakedTake take = constructedTake("t", 30, true);
  const ClipSource mirrored = clipSourceOf(take, true, Axis::X);
  expectSameMotion(mirrored.motion, mirror(take.prepared, Axis::X));
  EXPECT_EQ(mirrored.leftContact, take.mirrored->left);
  BakedTake noMirror = take;
  noMirror.mirrored.reset();
  EXPECT_THROW(clipSourceOf(noMirror, true, Axis::X), SynthesisError);
}

void expectRejected(const fs::path& path, const std::string& needle, bool onRead = false) {
  try {
    const ClipDatabaseFile file = ClipDatabaseFile::open(path);
    if (onRead) {
      for (const std::string& id : file.takeIds()) file.read(id);
    }
    ADD_FAILURE() << "accepted a damaged database; expected: " << needle;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ClipDatabaseFile, DamageIsAClearErrorNamingTheFile) {
  const fs::path dir = test::tempDir();
  const fs::path good = dir / "clips.bin";
  writeClipDatabase(good, sampleClips(), 7);
  const std::string bytes = readBytes(good);

  writeBytes(dir / "empty.bin", "");
  expectRejected(dir / "empty.bin", "at least 80 bytes");
  writeBytes(dir / "text.bin", std::string(200, 'x'));
  expectRejected(dir / "text.bin", "not a stepgraph clip database");
  writeBytes(dir / "short.bin", bytes.substr(0, bytes.size() - 9));
  expectRejected(dir / "short.bin", "truncated");
  std::string version = bytes;
  version[8] = 9;
  writeBytes(dir / "version.bin", version);
  expectRejected(dir / "version.bin", "expected " + std::to_string(kClipDatabaseVersion));
  std::string header = bytes;
  header[40] ^= 1;  // inside the table digest
  writeBytes(dir / "header.bin", header);
  expectRejected(dir / "header.bin", "digest");
  std::string index = bytes;
  index[index.size() - 3] ^= 0x40;
  writeBytes(dir / "index.bin", index);
  expectRejected(dir / "index.bin", "checksum");
  std::string block = bytes;
  block[200] ^= 0x10;
  writeBytes(dir / "block.bin", block);
  expectRejected(dir / "block.bin", "damaged", true);
  expectRejected(dir / "absent.bin", "cannot open");
  expectRejected(dir, "regular file");
}

TEST(ClipDatabaseFile, FromMemoryChecksTheSameAsFromAFile) {
  const fs::path good = test::tempDir() / "clips.bin";
  writeClipDatabase(good, sampleClips(), 7);
  const ClipDatabaseFile mapped = ClipDatabaseFile::open(good);
  const ClipDatabaseFile memory = ClipDatabaseFile::fromBytes(readBytes(good), "in memory");
  EXPECT_EQ(memory.digest(), mapped.digest());
  EXPECT_EQ(memory.takeIds(), mapped.takeIds());
  expectSameMotion(memory.read("a/walk.bvh").prepared, mapped.read("a/walk.bvh").prepared);
  try {
    ClipDatabaseFile::fromBytes(readBytes(good).substr(0, 50), "in memory");
    ADD_FAILURE() << "accepted 50 bytes";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "in memory");
  }
}

}  // namespace
}  // namespace stepgraph::io
