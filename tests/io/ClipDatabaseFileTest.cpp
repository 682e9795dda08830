// clips.bin on constructed takes: what is written reads back bit for bit (joints that never
// move stored once, mirrored contacts, preferences, skeletons from the index), and every kind
// of damage (truncation, another format, a flipped byte in the header, the index or a block)
// is a ParseError naming the file, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>

#include "ConstructedSkeleton.h"
#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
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
  s.addJoint(test::travellingRoot());
  s.addJoint(test::rotatingJoint("LeftKnee", 0, {0.1, -0.45, 0.0}));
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
    take.prepared.setLocalTranslationM(
        f, 0, Eigen::Vector3d{0.02 * f, 0.9 + 0.01 * std::sin(f), 1e-13 * f});
    take.prepared.setLocalRotation(
        f, 0, Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * f, Eigen::Vector3d::UnitY())));
    take.prepared.setLocalRotation(
        f, 1,
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * std::sin(0.2 * f), Eigen::Vector3d::UnitX())));
    take.prepared.setLocalTranslationM(f, 1, s.joint(1).restOffsetM);
    take.prepared.setLocalTranslationM(f, 2, s.joint(2).restOffsetM);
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
  expectRejected(dir / "version.bin",
                 "clip database format 9, expected " + std::to_string(kOldestClipDatabaseVersion) +
                     " to " + std::to_string(kClipDatabaseVersion) + " (written by a newer");
  version[8] = 1;
  writeBytes(dir / "version1.bin", version);
  expectRejected(dir / "version1.bin", "clip database format 1, expected");
  expectRejected(dir / "version1.bin", "re-run `stepgraph analyze` to rebuild it");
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

// A crafted database: one take of `frames` frames whose joints are all "constant" (stored once),
// so its block holds two contact flags per frame and little else, with every checksum
// recomputed (they detect accidents, not tampering). The format is written out here from
// its description (ClipDatabaseFile.h), starting from a real encoding of a two-frame take.
// `contacts` false: the block ends after its stored values, as tests/hostile/craft-clipdb.py
// crafts it (a decoder that allocates first never reaches the contacts).
std::string craftedDatabase(std::uint32_t frames, bool contacts = true) {
  BakedClips clips;
  BakedTake take = constructedTake("crafted.bvh", 2, false);
  for (int j = 0; j < take.prepared.jointCount(); ++j) {  // every joint constant
    take.prepared.setLocalTranslationM(1, j, take.prepared.localTranslationM(0, j));
    take.prepared.setLocalRotation(1, j, take.prepared.localRotation(0, j));
  }
  take.original.supportHeightM.clear();
  clips.takes.push_back(take);
  const std::string file = encodeClipDatabase(clips, 7).bytes;
  auto u32At = [&file](size_t at) {
    std::uint32_t v;
    std::memcpy(&v, file.data() + at, sizeof v);
    return v;
  };
  auto u64At = [&file](size_t at) {
    std::uint64_t v;
    std::memcpy(&v, file.data() + at, sizeof v);
    return v;
  };
  const std::uint64_t indexOffset = u64At(40), indexSize = u64At(48);
  const std::string index = file.substr(indexOffset, indexSize);
  const size_t idBytes = u32At(indexOffset + 4);
  const size_t entry = 4 + 4 + idBytes;  // the take's offset, size, checksum follow the id
  std::uint64_t blockOffset, blockSize;
  std::memcpy(&blockOffset, index.data() + entry, 8);
  std::memcpy(&blockSize, index.data() + entry + 8, 8);
  std::string block = file.substr(blockOffset, blockSize);
  // The contacts of a two-frame copy without support levels: 32 bytes at the end, after the
  // copy count (1) and its padding.
  size_t copies = block.size() - 32 - 1;
  while (block[copies] == 0) --copies;
  block.resize(copies);
  std::memcpy(block.data() + 4 + idBytes + 8, &frames, 4);  // the frame count
  auto append = [&block](const void* p, size_t n) { block.append(static_cast<const char*>(p), n); };
  auto align8 = [&block] { block.resize((block.size() + 7) / 8 * 8, '\0'); };
  if (contacts) {
    const std::uint8_t one = 1;
    append(&one, 1);
    align8();
    for (int foot = 0; foot < 2; ++foot) {
      append(&frames, 4);
      block.append(frames, '\0');
    }
    align8();
    const std::uint32_t zero = 0;
    append(&zero, 4);
    append(&zero, 4);
    const double floor = 0.0;
    append(&floor, 8);
  }
  // Reassembled: header, the block, the index with the block's new size and checksum.
  std::string out = file.substr(0, blockOffset) + block;
  out.resize((out.size() + 7) / 8 * 8, '\0');
  std::string newIndex = index;
  const std::uint64_t size = block.size(), checksum = clipChecksum64(block.data(), block.size());
  std::memcpy(newIndex.data() + entry + 8, &size, 8);
  std::memcpy(newIndex.data() + entry + 16, &checksum, 8);
  const std::uint64_t newIndexOffset = out.size();
  out += newIndex;
  const std::uint64_t total = out.size(), newIndexSize = newIndex.size();
  const std::uint64_t indexChecksum = clipChecksum64(newIndex.data(), newIndex.size());
  std::memcpy(out.data() + 16, &total, 8);
  std::memcpy(out.data() + 40, &newIndexOffset, 8);
  std::memcpy(out.data() + 48, &newIndexSize, 8);
  std::memcpy(out.data() + 56, &indexChecksum, 8);
  const std::uint64_t digest = clipChecksum64(out.data(), 64);
  std::memcpy(out.data() + 64, &digest, 8);
  return out;
}

TEST(ClipDatabaseFile, ACraftedTakeIsHeldToTheLimitsBeforeItIsAllocated) {
  // The crafting is right: a modest take decodes, with every frame the copy of the first.
  const ClipDatabaseFile small = ClipDatabaseFile::fromBytes(craftedDatabase(1000), "small.bin");
  const BakedTake read = small.read("crafted.bvh");
  EXPECT_EQ(read.prepared.frameCount(), 1000);
  EXPECT_EQ(read.original.left.size(), 1000u);
  // 1.6 million frames in a block without their contacts (within the frames limit, far beyond
  // what its bytes hold) and 10 million (beyond the limit): refused, naming what is wrong,
  // instead of allocating 2.4 GB and 17 GB.
  for (const std::uint32_t frames : {1'600'000u, 10'000'000u}) {
    SCOPED_TRACE(frames);
    const fs::path path = test::tempDir() / "clips.bin";
    {
      std::ofstream out(path, std::ios::binary);
      const std::string bytes = craftedDatabase(frames, false);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    const ClipDatabaseFile file = ClipDatabaseFile::open(path);  // header, index: fine
    try {
      file.read("crafted.bvh");
      ADD_FAILURE() << "decoded a crafted take of " << frames << " frames";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), path.string());
      // Beyond the frames limit: refused by it; within it (the limits admit a 2-hour 240 Hz
      // capture), by the block's size, which a real take's frames pay for.
      const std::string expected =
          frames > Limits{}.frames
              ? "a take of " + std::to_string(frames) +
                    " frames is too long (limit frames = 4000000 frames; raise it with --limit "
                    "frames=N)"
              : "expected a motion that fits its block, found a motion of " +
                    std::to_string(frames) + " frames";
      EXPECT_NE(e.message().find(expected), std::string::npos) << e.what();
    }
  }
  // With its contacts, a block of 1.6 million frames of 3 joints pays for them (3.2 MB for
  // 173 MB of motion, a long take's size, which the defaults admit); a lower motion_bytes holds
  // it, as it holds a BVH's motion.
  Limits lower;
  lower.motionBytes = 128ull << 20;
  const ScopedLimits scoped(lower);
  try {
    ClipDatabaseFile::fromBytes(craftedDatabase(1'600'000), "raised.bin").read("crafted.bvh");
    ADD_FAILURE() << "decoded beyond motion_bytes";
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find("--limit motion_bytes="), std::string::npos) << e.what();
  }
}

// The file is read, not mapped: replaced in place while open (cp over it), it is reported as
// changed instead of killing the reader with SIGBUS.
TEST(ClipDatabaseFile, AFileRewrittenUnderTheReaderIsReportedAsChanged) {
  const fs::path path = test::tempDir() / "clips.bin";
  writeClipDatabase(path, sampleClips(), 7);
  const ClipDatabaseFile file = ClipDatabaseFile::open(path);
  // Rewritten in place, shorter (as `cp` truncates first): the same inode.
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "SGCLIPDB";
  }
  try {
    file.read("a/walk.bvh");
    ADD_FAILURE() << "read a block of a truncated file";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.message().find("changed while it was read"), std::string::npos) << e.what();
  }
  // Renamed over instead (what analyze does): the file opened first stays readable.
  writeClipDatabase(path, sampleClips(), 7);
  const ClipDatabaseFile opened = ClipDatabaseFile::open(path);
  writeClipDatabase(path, BakedClips{}, 8);
  EXPECT_EQ(opened.read("a/walk.bvh").prepared.frameCount(), 40);
}

}  // namespace
}  // namespace stepgraph::io

namespace stepgraph::io {
namespace {

// The database analyze streams (takes spooled as their tasks bake them, in any order, with
// takes the table does not index) is byte for byte the one encoded in memory from the takes it
// indexes, and outputs.json's hash is the hash of those bytes.
// The checksum's definition (ClipDatabaseFile.h), by values computed apart from the code (a
// few lines of Python over the same definition, as tests/hostile/craft-clipdb.py has them).
TEST(ClipChecksum, IsFnvOverLittleEndianWordsThenTheLength) {
  auto sum = [](const std::string& s) { return hex64(clipChecksum64(s.data(), s.size())); };
  EXPECT_EQ(sum(""), "af63bd4c8601b7df");
  EXPECT_EQ(sum("a"), "089be307b544f397");
  EXPECT_EQ(sum("abcdefgh"), "e8f7192949dab24c");
  EXPECT_EQ(sum("abcdefghi"), "b7dbaa287fb4fa62");
  // A trailing zero byte is a byte: the length tells it from its absence.
  EXPECT_EQ(sum(std::string("abcdefgh\0", 9)), "b6ad46287eb41fb7");
}

// Every byte a checksum covers (the header up to its digest and the digest itself, each take's
// block, the index), flipped in any bit, is refused: when the file is opened (header, index) or
// when the take is read (its block). Only the zero padding between blocks is covered by none.
TEST(ClipDatabaseFile, AFlippedByteInTheHeaderTheIndexOrAnyBlockIsRefused) {
  const std::string bytes = encodeClipDatabase(sampleClips(), 7).bytes;
  const ClipDatabaseFile good = ClipDatabaseFile::fromBytes(bytes, "good.bin");
  std::uint64_t indexOffset = 0;
  std::memcpy(&indexOffset, bytes.data() + 40, 8);
  // Which bytes each kind of check covers.
  std::vector<char> covered(bytes.size(), 0);
  for (size_t i = 0; i < 72; ++i) covered[i] = 'h';
  for (size_t i = indexOffset; i < bytes.size(); ++i) covered[i] = 'i';
  // The blocks' offsets and sizes, from the index (id, offset, size, checksum, skeleton ...):
  // found as each take's id string followed by an in-range offset.
  int blocks = 0;
  for (const std::string& id : good.takeIds()) {
    const std::string key =
        std::string(1, static_cast<char>(id.size())) + std::string(3, '\0') + id;
    const size_t at = bytes.find(key, indexOffset);
    ASSERT_NE(at, std::string::npos) << id;
    std::uint64_t offset = 0, size = 0;
    std::memcpy(&offset, bytes.data() + at + key.size(), 8);
    std::memcpy(&size, bytes.data() + at + key.size() + 8, 8);
    ASSERT_LE(offset + size, indexOffset);
    for (size_t i = offset; i < offset + size; ++i) covered[i] = 'b';
    ++blocks;
  }
  ASSERT_EQ(blocks, 2);
  std::map<char, int> refused, flipped;
  for (size_t i = 0; i < bytes.size(); ++i) {
    if (!covered[i]) continue;
    for (int bit : {0, 7}) {  // the lowest and the highest bit of the byte
      std::string damaged = bytes;
      damaged[i] = static_cast<char>(damaged[i] ^ (1 << bit));
      ++flipped[covered[i]];
      try {
        const ClipDatabaseFile file = ClipDatabaseFile::fromBytes(damaged, "damaged.bin");
        for (const std::string& id : file.takeIds()) file.read(id);
        ADD_FAILURE() << "a flip of bit " << bit << " of byte " << i << " (" << covered[i]
                      << ") was accepted";
      } catch (const ParseError& e) {
        EXPECT_EQ(e.file(), "damaged.bin");
        ++refused[covered[i]];
      }
    }
  }
  EXPECT_EQ(refused, flipped);
  EXPECT_GT(flipped['h'], 0);
  EXPECT_GT(flipped['b'], 0);
  EXPECT_GT(flipped['i'], 0);
}

// Format 2 (the same layout, its checksums byte-wise FNV-1a) is still read: the same takes, bit
// for bit, as the format 3 file they were rewritten from; and its blocks copy into a spool with
// format 3 checksums (ClipDatabaseFile::block), giving the format 3 file.
std::string asFormat2(const std::string& file) {
  std::string out = file;
  const std::uint32_t two = 2;
  std::memcpy(out.data() + 8, &two, 4);
  std::uint64_t indexOffset = 0, indexSize = 0;
  std::memcpy(&indexOffset, out.data() + 40, 8);
  std::memcpy(&indexSize, out.data() + 48, 8);
  size_t at = indexOffset;
  auto u32 = [&out, &at] {
    std::uint32_t v;
    std::memcpy(&v, out.data() + at, 4);
    at += 4;
    return v;
  };
  const std::uint32_t takes = u32();
  for (std::uint32_t t = 0; t < takes; ++t) {
    at += u32();  // the id
    std::uint64_t offset = 0, size = 0;
    std::memcpy(&offset, out.data() + at, 8);
    std::memcpy(&size, out.data() + at + 8, 8);
    const std::uint64_t sum = fnv1a64(out.data() + offset, size);
    std::memcpy(out.data() + at + 16, &sum, 8);
    at += 24;
    const std::uint32_t joints = u32();
    for (std::uint32_t j = 0; j < joints; ++j) {
      at += u32();       // name
      at += 4 + 24 + 1;  // parent, offset, end site
      at += u32();       // channels
    }
  }
  const std::uint64_t indexSum = fnv1a64(out.data() + indexOffset, indexSize);
  std::memcpy(out.data() + 56, &indexSum, 8);
  const std::uint64_t digest = fnv1a64(out.data(), 64);
  std::memcpy(out.data() + 64, &digest, 8);
  return out;
}

TEST(ClipDatabaseFile, FormatTwoIsStillReadWithItsByteWiseChecksums) {
  const BakedClips clips = sampleClips();
  const EncodedClipDatabase encoded = encodeClipDatabase(clips, 7);
  const ClipDatabaseFile current = ClipDatabaseFile::fromBytes(encoded.bytes, "v3.bin");
  EXPECT_EQ(current.version(), kClipDatabaseVersion);
  const std::string old = asFormat2(encoded.bytes);
  ASSERT_NE(old, encoded.bytes);
  const fs::path path = test::tempDir() / "v2.bin";
  writeBytes(path, old);
  const ClipDatabaseFile file = ClipDatabaseFile::open(path);
  EXPECT_EQ(file.version(), 2u);
  EXPECT_EQ(file.takeIds(), current.takeIds());
  for (const std::string& id : file.takeIds()) {
    const BakedTake a = file.read(id), b = current.read(id);
    expectSameMotion(a.prepared, b.prepared);
    EXPECT_EQ(a.original.left, b.original.left);
    EXPECT_EQ(a.mirrored.has_value(), b.mirrored.has_value());
  }
  // Its checksums are format 2's: a format 3 reader of those bytes would refuse them, and a
  // flipped block byte is still caught.
  std::string damaged = old;
  damaged[200] ^= 0x10;
  const fs::path damagedPath = test::tempDir() / "v2-damaged.bin";
  writeBytes(damagedPath, damaged);
  expectRejected(damagedPath, "damaged", true);

  // Copied block by block into a spool: the format 3 file, byte for byte.
  ClipDatabaseSpool spool(clips.lateralAxis);
  for (const std::string& id : file.takeIds()) {
    const ClipDatabaseFile::Block block = file.block(id);
    EXPECT_EQ(block.checksum, clipChecksum64(block.bytes.data(), block.bytes.size()));
    spool.addBlock(id, block.bytes, block.checksum, file.skeleton(id));
  }
  const ClipDatabaseSpool::Database database =
      spool.database(spool.takeIds(), clips.preferences, 7);
  const fs::path copied = test::tempDir() / "copied.bin";
  {
    AtomicFile out(copied);
    spool.write(database, out);
    out.commit();
  }
  EXPECT_EQ(readBytes(copied), encoded.bytes);
}

TEST(ClipDatabaseSpool, CopiedBlocksGiveTheBytesOfTheDecodedTakes) {
  const BakedClips clips = sampleClips();
  const EncodedClipDatabase encoded = encodeClipDatabase(clips, 9);
  const ClipDatabaseFile file = ClipDatabaseFile::fromBytes(encoded.bytes, "shard.bin");
  ClipDatabaseSpool copied(clips.lateralAxis), decoded(clips.lateralAxis);
  for (const std::string& id : file.takeIds()) {
    const ClipDatabaseFile::Block block = file.block(id);
    copied.addBlock(id, block.bytes, block.checksum, file.skeleton(id));
    decoded.add(file.read(id));
  }
  EXPECT_THROW(copied.addBlock("a/walk.bvh", "x", 0, Skeleton{}), std::invalid_argument);
  const auto a = copied.database(copied.takeIds(), clips.preferences, 9);
  const auto b = decoded.database(decoded.takeIds(), clips.preferences, 9);
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.ref.digest, encoded.ref.digest);
  // A block whose bytes do not match its checksum is not copied.
  std::string damaged = encoded.bytes;
  damaged[200] ^= 0x01;
  const ClipDatabaseFile bad = ClipDatabaseFile::fromBytes(damaged, "bad.bin");
  bool refused = false;
  for (const std::string& id : bad.takeIds()) {
    try {
      bad.block(id);
    } catch (const ParseError& e) {
      refused = true;
      EXPECT_NE(std::string(e.what()).find("does not match its checksum"), std::string::npos);
    }
  }
  EXPECT_TRUE(refused);
}

TEST(ClipDatabaseSpool, WritesTheBytesTheInMemoryEncoderWrites) {
  const BakedClips clips = sampleClips();
  ClipDatabaseSpool spool(clips.lateralAxis);
  spool.add(clips.takes[1]);  // tasks finish in any order
  spool.add(constructedTake("c/unindexed.bvh", 30, true));
  spool.add(clips.takes[0]);
  EXPECT_THROW(spool.add(clips.takes[0]), std::invalid_argument);
  EXPECT_EQ(spool.takeIds(),
            (std::vector<std::string>{"a/walk.bvh", "b/run.bvh", "c/unindexed.bvh"}));
  const EncodedClipDatabase encoded = encodeClipDatabase(clips, 0x1234abcdull);
  const ClipDatabaseSpool::Database database =
      spool.database({"b/run.bvh", "a/walk.bvh"}, clips.preferences, 0x1234abcdull);
  EXPECT_EQ(database.ref.bytes, encoded.ref.bytes);
  EXPECT_EQ(database.ref.digest, encoded.ref.digest);
  const fs::path path = test::tempDir() / "streamed.bin";
  {
    AtomicFile file(path);
    spool.write(database, file);
    EXPECT_EQ(file.writtenBytes(), encoded.bytes.size());
    EXPECT_EQ(hex64(file.writtenHash()), outputHash(encoded.bytes));
    file.commit();
  }
  EXPECT_EQ(readBytes(path), encoded.bytes);
  // A spooled take decodes to the take as baked.
  const BakedTake back = spool.read("a/walk.bvh");
  expectSameMotion(back.prepared, clips.takes[0].prepared);
  EXPECT_EQ(back.original.left, clips.takes[0].original.left);
  EXPECT_THROW(spool.database({"d/never.bvh"}, {}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace stepgraph::io
