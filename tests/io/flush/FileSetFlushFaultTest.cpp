// An output set whose files are flushed on threads of their own (io::writeFileSet): a flush
// that fails for one file among several fails the whole set and leaves the previous set as it
// was, whichever file it is; the flushes overlap. This program replaces fsync (below): every
// call goes to the kernel unless a test arms a failure for a file, by the name of its staged
// temporary (".NAME.tmp-PID-N.EXT").
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "TestData.h"
#include "stepgraph/io/AtomicFile.h"

namespace {

namespace fs = std::filesystem;

// What fsync does in this program, set by the tests (under `mutex`).
struct FlushFaults {
  std::mutex mutex;
  std::condition_variable changed;
  std::set<std::string> failing;  // file stems whose flush fails with EIO
  std::string waiter, awaited;    // the flush of `waiter` waits until `awaited`'s has started
  std::set<std::string> started;  // the stems whose flush started
  bool awaitedSeen = false;
};
FlushFaults& faults() {
  static FlushFaults f;
  return f;
}

// The stem of a staged temporary file (".beta.tmp-123-4.csv" -> "beta"), or empty.
std::string stagedStem(int fd) {
  char link[64];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  std::error_code ec;
  const std::string name = fs::read_symlink(link, ec).filename().string();
  const size_t tmp = name.find(".tmp-");
  if (ec || name.empty() || name[0] != '.' || tmp == std::string::npos) return {};
  return name.substr(1, tmp - 1);
}

}  // namespace

// Replaces libc's fsync for the whole program (the writer's calls resolve to it).
extern "C" int fsync(int fd) {
  const std::string stem = stagedStem(fd);
  if (!stem.empty()) {
    FlushFaults& f = faults();
    std::unique_lock<std::mutex> lock(f.mutex);
    f.started.insert(stem);
    if (stem == f.awaited) f.awaitedSeen = true;
    f.changed.notify_all();
    if (stem == f.waiter) {
      // Serial flushes would never get there: the awaited file is written after this one.
      f.changed.wait_for(lock, std::chrono::seconds(20), [&] { return f.awaitedSeen; });
    }
    if (f.failing.count(stem)) {
      errno = EIO;
      return -1;
    }
  }
  return static_cast<int>(::syscall(SYS_fsync, fd));
}

namespace stepgraph::io {
namespace {

using test::readText;

struct ResetFaults {
  ResetFaults() { reset(); }
  ~ResetFaults() { reset(); }
  static void reset() {
    FlushFaults& f = faults();
    std::lock_guard<std::mutex> lock(f.mutex);
    f.failing.clear();
    f.started.clear();
    f.waiter.clear();
    f.awaited.clear();
    f.awaitedSeen = false;
  }
};

std::vector<OutputFile> set(const std::string& tag) {
  return {OutputFile::bytes("alpha.json", "{\"" + tag + "\": 1}"),
          OutputFile::bytes("beta.csv", tag + " beta"),
          OutputFile::bytes("gamma.md", "# " + tag),
          // A library writing the temporary itself (read back for its hash, then flushed).
          {"delta.bin", [tag](AtomicFile& f) {
             std::FILE* out = std::fopen(f.temporaryPath().c_str(), "wb");
             ASSERT_NE(out, nullptr);
             std::fputs((tag + " delta").c_str(), out);
             std::fclose(out);
           }}};
}

// Temporary files and set folders no link names, anywhere below `dir`.
int leftovers(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().filename().string().find(".tmp-") != std::string::npos;
  const fs::path current = fs::read_symlink(dir / kOutputSetFolder / "current").filename();
  for (const auto& e : fs::directory_iterator(dir / kOutputSetFolder / "sets"))
    n += e.path().filename() != current;
  return n;
}

void expectFirstSet(const fs::path& dir, const std::string& manifest) {
  EXPECT_EQ(readText(dir / "alpha.json"), "{\"first\": 1}");
  EXPECT_EQ(readText(dir / "beta.csv"), "first beta");
  EXPECT_EQ(readText(dir / "gamma.md"), "# first");
  EXPECT_EQ(readText(dir / "delta.bin"), "first delta");
  EXPECT_EQ(readText(dir / kOutputSetManifest), manifest);
  for (const char* name : {"alpha.json", "beta.csv", "gamma.md", "delta.bin"})
    EXPECT_NO_THROW(
        checkOutputSetMember(outputSetFolderOf(dir / name) / name, readText(dir / name)))
        << name;
  EXPECT_EQ(leftovers(dir), 0) << "the second set's staged files and folder are removed";
}

class FailedFlush : public ::testing::TestWithParam<std::string> {};

TEST_P(FailedFlush, OfOneFileAmongSeveralLeavesThePreviousSetIntact) {
  const ResetFaults reset;
  const fs::path dir = test::tempDir();
  writeFileSet(dir, set("first"));
  const std::string manifest = readText(dir / kOutputSetManifest);
  const std::string stem = GetParam();
  {
    std::lock_guard<std::mutex> lock(faults().mutex);
    faults().failing = {stem};
    faults().started.clear();
  }
  try {
    writeFileSet(dir, set("second"));
    FAIL() << "the flush of " << stem << " failed: the set must fail";
  } catch (const OutputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("flush"), std::string::npos) << what;
    EXPECT_NE(what.find("/" + stem + "."), std::string::npos) << what;
    EXPECT_NE(what.find("Input/output error"), std::string::npos) << what;
  }
  {
    // Every file written was flushed too: the failure did not stop the others half-way.
    std::lock_guard<std::mutex> lock(faults().mutex);
    EXPECT_EQ(faults().started.count(stem), 1u);
  }
  expectFirstSet(dir, manifest);
  // The failure is of that run only: the next one writes its set.
  ResetFaults::reset();
  writeFileSet(dir, set("third"));
  EXPECT_EQ(readText(dir / "beta.csv"), "third beta");
  EXPECT_EQ(readText(dir / "delta.bin"), "third delta");
  EXPECT_EQ(leftovers(dir), 1) << "only the previous set, kept for its readers";
}

INSTANTIATE_TEST_SUITE_P(EachFile, FailedFlush,
                         ::testing::Values("alpha", "beta", "gamma", "delta", "outputs"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

TEST(FileSetFlush, TwoFailuresNameTheFirstFileInTheSetsOrder) {
  const ResetFaults reset;
  const fs::path dir = test::tempDir();
  writeFileSet(dir, set("first"));
  const std::string manifest = readText(dir / kOutputSetManifest);
  {
    std::lock_guard<std::mutex> lock(faults().mutex);
    faults().failing = {"gamma", "beta"};
  }
  try {
    writeFileSet(dir, set("second"));
    FAIL();
  } catch (const OutputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("beta.csv"), std::string::npos) << what;
    EXPECT_EQ(what.find("gamma.md"), std::string::npos) << what;
  }
  expectFirstSet(dir, manifest);
}

TEST(FileSetFlush, FlushesOverlapWithWritingTheNextFiles) {
  // alpha's flush waits for gamma's to start: with one flush after another (or a flush before
  // the next file is written) it would wait its 20 s out and the set would take that long.
  const ResetFaults reset;
  const fs::path dir = test::tempDir();
  {
    std::lock_guard<std::mutex> lock(faults().mutex);
    faults().waiter = "alpha";
    faults().awaited = "gamma";
  }
  const auto start = std::chrono::steady_clock::now();
  writeFileSet(dir, set("first"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  {
    std::lock_guard<std::mutex> lock(faults().mutex);
    EXPECT_TRUE(faults().awaitedSeen) << "gamma's flush never started while alpha's waited";
  }
  EXPECT_LT(seconds, 15.0);
  EXPECT_EQ(readText(dir / "gamma.md"), "# first");
  EXPECT_EQ(leftovers(dir), 0);
}

}  // namespace
}  // namespace stepgraph::io
