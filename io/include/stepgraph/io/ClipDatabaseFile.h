#pragma once
// clips.bin: the clip database (analytics/ClipDatabase.h) as one binary file beside
// lookup.json, written once by `stepgraph analyze` and read (not mapped: a file rewritten under
// a mapping kills its reader with SIGBUS) by everything that
// synthesises. Layout (little-endian, every array 8-byte aligned, docs/architecture.md):
//
//   header   magic "SGCLIPDB", format version, byte-order tag, file size, take count,
//            mirror axis, the table digest (clipTableDigest), index offset/size/checksum
//   blocks   one per take: motion metadata, per-joint "constant" flags, rotations
//            and translations (a joint whose channel never changes is stored once), then
//            the contacts of the take and of its mirrored copy; float64 throughout, so a
//            synthesis from the file is bit-identical to one from the analysis in memory
//   index    per take: id, block offset, size, checksum and skeleton (a synthesis
//            checks the skeletons of all the takes it considers); then per clip of the
//            table its traits (ClipTraits: gait step, climb, travel against facing, turn,
//            flight), so that a synthesis ranks candidates and decodes only the takes it blends
//
// Opening checks the header and the index (cheap); a take's block is checked against its
// checksum when it is read, so a synthesis reads and verifies only the takes it blends. The
// checksums (of each block, of the index, and the header's digest) are clipChecksum64 from
// format 3 on; format 2 files, whose checksums are byte-wise FNV-1a, are read as well.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "stepgraph/analytics/ClipDatabase.h"
#include "stepgraph/analytics/LookupTable.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph::io {

/// 2: per clip its traits (gait step, climb, travel against facing, turn, contacts at its ends,
/// flight frames and gravity) instead of one preference flag.
/// 3: the same layout, its checksums clipChecksum64 over 8-byte words instead of FNV-1a byte by
/// byte (eight times fewer steps: the byte-wise hash was 4 % of `synth` and a third of `merge`).
inline constexpr std::uint32_t kClipDatabaseVersion = 3;
/// The oldest format still read (its checksums verified byte-wise); older ones are refused with
/// a message saying to re-run `stepgraph analyze`.
inline constexpr std::uint32_t kOldestClipDatabaseVersion = 2;
inline constexpr const char* kClipDatabaseFileName = "clips.bin";

/// The checksum of clips.bin from format 3 on: FNV-1a's step taken over 64-bit words. With
/// P = 0x100000001b3 and h starting at 0xcbf29ce484222325, each 8 bytes of `data`, read as a
/// little-endian 64-bit word w, give h = (h XOR w) * P (mod 2^64); the last 1-7 bytes, if any,
/// are one more word zero-extended (they are its low bytes); then h = (h XOR bytes) * P, so that
/// trailing zero bytes count. Each step is a bijection of h, so a change within one word (a
/// flipped byte, any damage up to 8 aligned bytes) always changes the checksum. Not a
/// cryptographic hash: it detects accidents, not tampering.
std::uint64_t clipChecksum64(const void* data, std::size_t bytes);

/// A clip database in memory and what the table records of it.
struct EncodedClipDatabase {
  std::string bytes;
  ClipDatabaseRef ref;
};
/// The bytes of the clip database of `clips`, to be written as `fileName` beside its table
/// (as one file of analyze's output set, writeFileSet). `tableDigest` is clipTableDigest() of
/// the table the clips belong to.
EncodedClipDatabase encodeClipDatabase(const BakedClips& clips, std::uint64_t tableDigest,
                                       const std::string& fileName = kClipDatabaseFileName);

/// A clip database built as the analysis goes: each take's block encoded when its task bakes
/// it (any thread) and spooled to an unnamed temporary file, so that memory holds no motion
/// past its take's task. database() then lays out the file for the takes the table's clips
/// index, and write() copies their blocks into clips.bin in pieces: the same bytes as
/// encodeClipDatabase of the same takes, in bounded memory however many takes there are.
class ClipDatabaseSpool {
 public:
  /// Creates the spool in the temporary folder (TMPDIR). Throws OutputError.
  explicit ClipDatabaseSpool(Axis lateralAxis);
  ~ClipDatabaseSpool();
  ClipDatabaseSpool(const ClipDatabaseSpool&) = delete;
  ClipDatabaseSpool& operator=(const ClipDatabaseSpool&) = delete;

  Axis lateralAxis() const;
  /// Encodes and spools one take (thread-safe). Throws OutputError (a full disk) and
  /// std::invalid_argument for a take added twice.
  void add(const BakedTake& take);
  std::vector<std::string> takeIds() const;  ///< sorted
  std::uint64_t spooledBytes() const;
  /// Spools a block as another database holds it (ClipDatabaseFile::block: checksum verified),
  /// without decoding and encoding it again: `stepgraph merge` copies its shards' blocks so.
  /// The same bytes as add() of the decoded take. Thread-safe; throws as add() does.
  void addBlock(const std::string& id, const std::string& block, std::uint64_t checksum,
                const Skeleton& skeleton);
  /// Decodes a spooled take (tests, and callers that want one take back).
  BakedTake read(const std::string& id) const;

  /// The layout of the database of the takes `ids` (each spooled) with the table's clip
  /// preferences: what the table records of it, and what write() copies.
  struct Database {
    ClipDatabaseRef ref;
    std::string header, index;
    struct Block {
      std::uint64_t spoolOffset = 0, size = 0;
    };
    std::vector<Block> blocks;
  };
  Database database(const std::vector<std::string>& ids,
                    const std::vector<ClipPreference>& preferences, std::uint64_t tableDigest,
                    const std::string& fileName = kClipDatabaseFileName) const;
  /// Writes the database to `file` (hashed as it is written, AtomicFile::write).
  void write(const Database& database, AtomicFile& file) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes `clips` atomically to `path` on its own (encodeClipDatabase, writeFileAtomic);
/// returns what the table records of it.
ClipDatabaseRef writeClipDatabase(const std::filesystem::path& path, const BakedClips& clips,
                                  std::uint64_t tableDigest);

/// An open clips.bin: header and index read, blocks read when decoded (pread on the descriptor
/// opened first; a file that changes meanwhile is a ParseError saying so). Every malformed byte
/// gives a ParseError naming the file and what was
/// expected; nothing is trusted before it is checked.
class ClipDatabaseFile {
 public:
  /// Opens the file, reads and checks the header and the index. Throws ParseError.
  static ClipDatabaseFile open(const std::filesystem::path& path);
  /// The same checks on a database held in memory; `name` names it in errors (fuzzing, tests).
  static ClipDatabaseFile fromBytes(std::string bytes, const std::filesystem::path& name);
  ClipDatabaseFile(ClipDatabaseFile&&) noexcept;
  ClipDatabaseFile& operator=(ClipDatabaseFile&&) noexcept;
  ~ClipDatabaseFile();

  const std::filesystem::path& path() const;
  std::uint64_t fileBytes() const;
  /// The database's own digest (header and index): what lookup.json records.
  std::string digest() const;
  std::uint64_t tableDigest() const;
  Axis lateralAxis() const;
  /// The takes held, sorted.
  std::vector<std::string> takeIds() const;
  bool contains(const std::string& id) const;
  /// A take's skeleton (from the index: no block is decoded). Throws ParseError.
  const Skeleton& skeleton(const std::string& id) const;
  /// The table's clip preferences, as baked.
  std::vector<ClipPreference> preferences() const;
  /// Decodes one take, checking its block's checksum first, and the take against this run's
  /// limits (frames, joints, motion_bytes) before allocating it. Throws ParseError.
  BakedTake read(const std::string& id) const;
  /// A take's block as stored, its checksum verified, and its checksum in the current format
  /// (recomputed for an older file): what ClipDatabaseSpool::addBlock copies. The block's take id
  /// is checked; the rest of it is not decoded (read() does that). Throws ParseError.
  struct Block {
    std::string bytes;
    std::uint64_t checksum = 0;
  };
  Block block(const std::string& id) const;
  /// The format version of the file (kOldestClipDatabaseVersion .. kClipDatabaseVersion).
  std::uint32_t version() const;

 private:
  struct Impl;
  explicit ClipDatabaseFile(std::unique_ptr<Impl> impl);
  /// Reads and checks the header and the index (from the file or the owned bytes).
  static ClipDatabaseFile checked(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// 16 lower-case hex digits.
std::string hex64(std::uint64_t value);

}  // namespace stepgraph::io
