// readBvh reads a file piece by piece (the frames straight into the motion, the text never held
// whole): it must read, refuse and report every file exactly as readBvhText does on the whole
// text, wherever the pieces are cut (inside a number, between the '\r' and '\n' of a line end,
// inside the header), and refuse a file without line ends after line_bytes, not after reading it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph::io {
namespace {

namespace fs = std::filesystem;

const std::string kHierarchy =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Yrotation Xrotation\n  JOINT Chest\n  {\n    OFFSET 0 0.5 0\n    CHANNELS 3 "
    "Zrotation Yrotation Xrotation\n    End Site\n    {\n      OFFSET 0 1.0 0\n    }\n  }\n}\n";

std::string withEol(const std::string& s, const std::string& eol) {
  std::string out;
  for (char c : s) out += c == '\n' ? eol : std::string(1, c);
  return out;
}

// File shapes the reader accepts and refuses: the pieces must not change a byte of the outcome.
std::vector<std::string> shapes() {
  const std::string frames =
      "MOTION\nFrames: 3\nFrame Time: 0.01\n0.1 1.0 0.2 0 0 0 0 0 0\n"
      "1000.25 1.0 0.3 90 0 0 0 0 90\n  \n2e3 -1.5e-3 7 10 20 30 40 50 60\n";
  std::vector<std::string> out;
  for (const char* eol : {"\n", "\r\n", "\r"}) {
    out.push_back(withEol(kHierarchy + frames, eol));
    out.push_back(withEol(kHierarchy + frames, eol) + "1 2 3\n4 5 6 7 8 9 1 2 3\n");  // extra
    std::string noFinal = withEol(kHierarchy + frames, eol);
    noFinal.resize(noFinal.size() - std::string(eol).size());
    out.push_back(noFinal);
  }
  out.push_back(kHierarchy +
                "motion\nFRAMES:2\nframe time:\t0.01\n0 1 0 0 0 0 0 0 0\n0 1 0 0 0 0 0 0 0\n");
  // Refused: in the frames, and in the header (read again as one text for its message).
  out.push_back(kHierarchy + "MOTION\nFrames: 3\nFrame Time: 0.01\n0 1 0 0 0 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 2\nFrame Time: 0.01\n0 1 0 0 0 0 0 0\n0 1 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 1 0 0 x 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 1 0 0 nan 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 1 0 0 0 0 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 2\nFrame Time: 0.01\n0 1 0 0 0 0 0");
  out.push_back(kHierarchy + "MOTION\nFrames: 1\nFrame Time: 0\n0 1 0 0 0 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 1\nFrame Time: 0.01 s\n0 1 0 0 0 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 1\n0 1 0 0 0 0 0 0 0\n");
  out.push_back(kHierarchy + "MOTION\nFrames: 1000000000\nFrame Time: 0.01\n0 1 0 0 0 0 0 0 0\n");
  out.push_back("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\nFrame Time: 0.01\n");
  out.push_back("");
  out.push_back("MOTION\n");
  return out;
}

struct Outcome {
  bool ok = false;
  std::string error;
  Motion motion;
};

Outcome outcome(const std::function<Motion()>& read) {
  Outcome o;
  try {
    o.motion = read();
    o.ok = true;
  } catch (const ParseError& e) {
    o.error = e.what();
  }
  return o;
}

void expectSame(const Outcome& text, const Outcome& pieces, const std::string& where) {
  ASSERT_EQ(text.ok, pieces.ok) << where << ": " << text.error << " | " << pieces.error;
  if (!text.ok) {
    EXPECT_EQ(text.error, pieces.error) << where;
    return;
  }
  const Motion& a = text.motion;
  const Motion& b = pieces.motion;
  ASSERT_EQ(a.frameCount(), b.frameCount()) << where;
  ASSERT_EQ(a.jointCount(), b.jointCount()) << where;
  EXPECT_EQ(a.frameTimeS(), b.frameTimeS()) << where;
  EXPECT_EQ(a.source().warnings, b.source().warnings) << where;
  EXPECT_EQ(a.source().fileFrameCount, b.source().fileFrameCount) << where;
  for (int f = 0; f < a.frameCount(); ++f) {
    for (int j = 0; j < a.jointCount(); ++j) {
      EXPECT_EQ(a.localTranslationM(f, j), b.localTranslationM(f, j)) << where << " " << f;
      EXPECT_EQ(a.localRotation(f, j).coeffs(), b.localRotation(f, j).coeffs()) << where;
    }
  }
}

TEST(BvhStream, PiecesReadEveryShapeAsTheWholeTextDoes) {
  const fs::path dir = test::tempDir();
  int index = 0;
  for (const std::string& text : shapes()) {
    const fs::path path = dir / ("shape" + std::to_string(index++) + ".bvh");
    std::ofstream(path, std::ios::binary) << text;
    const Outcome whole = outcome([&] { return readBvhText(text, path.string()); });
    for (const size_t piece :
         {size_t{1}, size_t{2}, size_t{3}, size_t{7}, size_t{64}, InputFile::kPieceBytes}) {
      expectSame(whole, outcome([&] { return readBvh(path, {}, piece); }),
                 path.filename().string() + " in pieces of " + std::to_string(piece));
    }
  }
  EXPECT_GT(index, 20);
}

// The corpus' own files (hostile and fixtures), in pieces of 5 bytes and whole.
TEST(BvhStream, TheHostileCorpusReadsAsTheWholeTextDoes) {
  int files = 0;
  for (const char* folder : {"tests/data/hostile/bvh", "tests/data/bvh"}) {
    for (const auto& entry : fs::directory_iterator(test::sourceDir() / folder)) {
      if (!entry.is_regular_file()) continue;
      const fs::path path = entry.path();
      const Outcome whole = outcome([&] { return readBvhText(readFileText(path), path.string()); });
      expectSame(whole, outcome([&] { return readBvh(path, {}, 5); }), path.string());
      expectSame(whole, outcome([&] { return readBvh(path); }), path.string());
      ++files;
    }
  }
  EXPECT_GE(files, 30);
}

// A file of 64 MiB without a line end (sparse: no disk used) is refused after line_bytes, with
// the file, the line and the limit, in the header and in the frames alike.
TEST(BvhStream, ALineWithoutEndIsRefusedAfterTheLineLimitNotAfterTheFile) {
  const fs::path dir = test::tempDir();
  const fs::path header = dir / "sparse-header.bvh";
  std::ofstream(header, std::ios::binary) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n";
  fs::resize_file(header, 64ull << 20);
  const fs::path frames = dir / "sparse-frames.bvh";
  std::ofstream(frames, std::ios::binary)
      << kHierarchy << "MOTION\nFrames: 1\nFrame Time: 0.01\n0 1 0";
  fs::resize_file(frames, 64ull << 20);
  for (const auto& [path, line] : {std::pair{header, 5}, std::pair{frames, 19}}) {
    try {
      (void)readBvh(path);
      ADD_FAILURE() << path << ": read";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find("line of more than 1048576 bytes (limit line_bytes = 1 MiB"),
                std::string::npos)
          << e.what();
    }
  }
}

// Over file_bytes: refused before reading, as readFileText refuses it.
TEST(BvhStream, AFileOverTheSizeLimitIsRefusedBeforeReading) {
  const fs::path path = test::tempDir() / "big.bvh";
  std::ofstream(path, std::ios::binary) << kHierarchy;
  Limits small;
  small.fileBytes = 100;
  const ScopedLimits scoped(small);
  try {
    (void)readBvh(path);
    ADD_FAILURE() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.message().find("more than an input may be (limit file_bytes = 100 bytes"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stepgraph::io
