// The faults an attack found (issue 25), end to end on the real binary: a failed analyze keeps
// the good set, links another user planted, outputs that are takes of a moved table, names that
// would run as HTML in report.md, /proc behind a take (BVH or C3D), a path beyond PATH_MAX, C3D
// files in folder mode, megabyte keys, the run's memory bound, subnormal numbers in a config.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRun.h"
#include "TestData.h"
#include "stepgraph/io/AtomicFile.h"

namespace stepgraph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;

// One shared take whose phases make a transition on their own (walk>run).
constexpr const char* kTake = "accad_CC-BY-3.0/Male1/Male1_C05_WalkToRun.bvh";

// A dataset of that take under `name` in `dir` (a copy: it is written over by some tests'
// refusals if they fail), with its manifest.
fs::path dataset(const fs::path& dir, const std::string& name = "walk_run.bvh") {
  fs::create_directories(dir);
  fs::copy_file(test::mocapDir() / kTake, dir / name, fs::copy_options::overwrite_existing);
  io::writeFileAtomic(dir / "MANIFEST.tsv", "file\tactions\n" + name + "\twalk>run\n");
  return dir / "MANIFEST.tsv";
}

std::vector<std::string> synthArgs(const fs::path& table, const fs::path& out) {
  return {"synth", "--table", table.string(), "--from", "walk",
          "--to",  "run",     "--v-from",     "1.4",    "--v-to",
          "3",     "--clamp", "-q",           "--out",  out.string()};
}

TEST(Faults, AFailedAnalyzeKeepsThePreviousSet) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const fs::path manifest = dataset(dir / "data");
  ASSERT_EQ(runCli({"analyze", manifest.string(), "--out", (dir / "out").string()}).exitCode, 0);
  const std::string table = io::readFileText(dir / "out" / "lookup.json");
  // A typo in the manifest: no take loads, no transition; nothing is written over the set.
  io::writeFileAtomic(dir / "data" / "TYPO.tsv", "file\tactions\nwalk_rn.bvh\twalk>run\n");
  const auto r =
      runCli({"analyze", (dir / "data" / "TYPO.tsv").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  EXPECT_EQ(io::readFileText(dir / "out" / "lookup.json"), table);
  EXPECT_EQ(runCli(synthArgs(dir / "out", dir / "s.bvh")).exitCode, 0);
}

TEST(Faults, AMovedTableStillProtectsItsTakes) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const fs::path manifest = dataset(dir / "data");
  ASSERT_EQ(runCli({"analyze", manifest.string(), "--out", (dir / "out").string()}).exitCode, 0);
  // Moved away from its data: the take's relative path no longer resolves.
  fs::create_directories(dir / "elsewhere");
  fs::rename(dir / "out", dir / "elsewhere" / "out");
  const std::string take = io::readFileText(dir / "data" / "walk_run.bvh");
  auto r = runCli(synthArgs(dir / "elsewhere" / "out", dir / "data" / "walk_run.bvh"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("is a take the table was analysed from"), std::string::npos) << r.err;
  EXPECT_EQ(io::readFileText(dir / "data" / "walk_run.bvh"), take);
  // A copy of the data (new files, new identities): still a motion file of the dataset.
  fs::create_directories(dir / "copy");
  fs::copy_file(dir / "data" / "walk_run.bvh", dir / "copy" / "walk_run.bvh");
  r = runCli(synthArgs(dir / "elsewhere" / "out", dir / "copy" / "walk_run.bvh"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("is the motion file walk_run.bvh of the dataset"), std::string::npos)
      << r.err;
  EXPECT_EQ(io::readFileText(dir / "copy" / "walk_run.bvh"), take);
  EXPECT_EQ(runCli(synthArgs(dir / "elsewhere" / "out", dir / "new.bvh")).exitCode, 0);
}

TEST(Faults, LinksAreNotWrittenThrough) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const fs::path manifest = dataset(dir / "data");
  ASSERT_EQ(runCli({"analyze", manifest.string(), "--out", (dir / "out").string()}).exitCode, 0);
  // Your own link named .bvh to something else: synth writes BVH only, wherever the link goes.
  io::writeFileAtomic(dir / "notes.txt", "notes");
  fs::create_symlink(dir / "notes.txt", dir / "link.bvh");
  auto r = runCli(synthArgs(dir / "out", dir / "link.bvh"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not a .bvh file"), std::string::npos) << r.err;
  EXPECT_EQ(io::readFileText(dir / "notes.txt"), "notes");
  if (::geteuid() != 0) return;  // the rest plants links owned by another user
  // Root-only files, and links to them another user planted where root's runs write.
  io::writeFileAtomic(dir / "root-only.conf", "secret");
  io::writeFileAtomic(dir / "root-only.bvh", "secret");
  ASSERT_EQ(::chmod((dir / "root-only.conf").c_str(), 0600), 0);
  fs::create_directories(dir / "shared");
  fs::create_symlink(dir / "root-only.bvh", dir / "shared" / "result.bvh");
  fs::create_symlink(dir / "root-only.conf", dir / "shared" / "report.md");
  for (const char* name : {"result.bvh", "report.md"})
    ASSERT_EQ(::lchown((dir / "shared" / name).c_str(), 12345, 12345), 0);
  r = runCli(synthArgs(dir / "out", dir / "shared" / "result.bvh"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("owned by another user (uid 12345)"), std::string::npos) << r.err;
  EXPECT_EQ(io::readFileText(dir / "root-only.bvh"), "secret");
  // analyze --out SHARED: the planted report.md is replaced by the set's link, not followed.
  r = runCli({"analyze", manifest.string(), "--out", (dir / "shared").string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(io::readFileText(dir / "root-only.conf"), "secret");
  EXPECT_NE(io::readFileText(dir / "shared" / "report.md").find("# stepgraph analysis report"),
            std::string::npos);
}

TEST(Faults, ReportMdShowsNamesAsWritten) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const std::string name = "<img src=x onerror=alert(1)>*bold*|pipe.bvh";
  const fs::path manifest = dataset(dir / "data", name);
  const auto r = runCli({"analyze", manifest.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string report = io::readFileText(dir / "out" / "report.md");
  EXPECT_EQ(report.find("<img"), std::string::npos);
  EXPECT_NE(report.find("&lt;img src=x onerror=alert(1)>\\*bold\\*\\|pipe.bvh"), std::string::npos)
      << report.substr(0, 3000);
}

TEST(Faults, TakesBehindProcAndPathsBeyondPathMaxAreFailures) {
  const fs::path dir = test::tempDir();
  fs::create_directories(dir / "data");
  fs::create_symlink("/proc/self/environ", dir / "data" / "env.bvh");
  // (Outside the folder: inside, it would be the same file as env.bvh, listed once.)
  fs::create_symlink("/proc/self/environ", dir / "env.c3d");
  // A lab's C3D export beside the takes: a file of the dataset, listed (a failure here: these
  // bytes are no C3D) and protected like the takes.
  io::writeFileAtomic(dir / "data" / "lab.c3d", "not read");
  // Folders of 200-byte names, nested beyond PATH_MAX, made one level at a time from the
  // previous one (no single path may be that long), a take at the bottom.
  const std::string part(200, 'd');
  int fd = ::open((dir / "data").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  for (int depth = 0; depth * 201 < PATH_MAX + 400; ++depth) {
    ASSERT_EQ(::mkdirat(fd, part.c_str(), 0755), 0);
    const int next = ::openat(fd, part.c_str(), O_RDONLY | O_DIRECTORY);
    ::close(fd);
    fd = next;
    ASSERT_GE(fd, 0);
  }
  const int take = ::openat(fd, "deep.bvh", O_WRONLY | O_CREAT, 0644);
  ASSERT_GE(take, 0);
  ::close(take);
  ::close(fd);
  const auto r =
      runCli({"analyze", "--json", (dir / "data").string(), "--out", (dir / "out").string()});
  const json j = json::parse(r.out);
  std::string failures;
  for (const auto& f : j["load_failures"]) failures += f.get<std::string>() + "\n";
  EXPECT_NE(failures.find("env.bvh: is a file of /proc"), std::string::npos) << failures;
  EXPECT_NE(failures.find("longer than the system's PATH_MAX"), std::string::npos) << failures;
  EXPECT_NE(failures.find("lab.c3d: at byte"), std::string::npos) << failures;
  EXPECT_EQ(r.err.find("PATH="), std::string::npos) << "the environment leaked";
  EXPECT_EQ(r.out.find("PATH="), std::string::npos) << "the environment leaked";
  // inspect reads a C3D file whole: the /proc file behind the link is refused.
  const auto inspect = runCli({"inspect", (dir / "env.c3d").string()});
  EXPECT_EQ(inspect.exitCode, 1);
  EXPECT_NE(inspect.err.find("env.c3d: is a file of /proc"), std::string::npos) << inspect.err;
  EXPECT_EQ(inspect.err.find("PATH="), std::string::npos) << "the environment leaked";
  EXPECT_EQ(inspect.out.find("PATH="), std::string::npos) << "the environment leaked";
  // No report may replace the C3D file.
  const auto evaluate =
      runCli({"evaluate", (dir / "data").string(), "--out", (dir / "data" / "lab.c3d").string()});
  EXPECT_EQ(evaluate.exitCode, 1);
  EXPECT_NE(evaluate.err.find("lab.c3d"), std::string::npos) << evaluate.err;
  EXPECT_EQ(io::readFileText(dir / "data" / "lab.c3d"), "not read");
  std::system(("rm -rf " + test::shellQuote(dir.string())).c_str());  // paths beyond PATH_MAX
}

TEST(Faults, MegabyteKeysAreCutInMessages) {
  const fs::path dir = test::tempDir();
  fs::create_directories(dir / "data");
  io::writeFileAtomic(dir / "data" / "MANIFEST.tsv", "file\tactions\n");
  const std::string key(3 << 20, 'k');
  io::writeFileAtomic(dir / "data" / "annotations.json",
                      "{\"schema\": \"stepgraph.annotations/1\", \"takes\": {\"" + key +
                          "\": {\"labels\": \"walk>" + std::string(1 << 20, 'l') + "\"}}}");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"analyze", (dir / "data" / "MANIFEST.tsv").string(), "--out",
                                 (dir / "out").string()},
        std::vector<std::string>{"annotate", "check", (dir / "data" / "annotations.json").string(),
                                 (dir / "data" / "MANIFEST.tsv").string()}}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 1) << r.err.substr(0, 500);
    EXPECT_LT(r.err.size() + r.out.size(), 64u << 10) << args[0];
    // Cut at 200 bytes (with what precedes the key in its token), never the megabytes.
    EXPECT_NE(r.err.find(std::string(180, 'k')), std::string::npos) << args[0];
    EXPECT_EQ(r.err.find(std::string(201, 'k')), std::string::npos) << args[0];
    EXPECT_NE(r.err.find("k..."), std::string::npos) << args[0];
  }
}

TEST(Faults, TheRunsMemoryIsBoundedWithAClearError) {
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path dir = test::tempDir();
  const auto r = runCli({"analyze", (test::mocapDir() / "MANIFEST.tsv").string(), "--out",
                         (dir / "out").string(), "--limit", "memory_bytes=16M"});
  // 16 MiB: the process and its largest take (analyze streams the corpus: the whole of it
  // peaks near 35 MiB, so 40 MiB, the bound here before, no longer stops it).
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("more than the run may use (limit memory_bytes = 16 MiB; raise it with "
                       "--limit memory_bytes=N); nothing written"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Faults, SubnormalNumbersInAConfigPrint) {
  const fs::path dir = test::tempDir();
  io::writeFileAtomic(dir / "c.json",
                      "{\"contact\": {\"slide_speed_mps\": 1e-308, \"slide_height_m\": 4.9e-324}}");
  const auto r = runCli({"analyze", "--print-config", "--config", (dir / "c.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["contact"]["slide_speed_mps"].get<double>(), 1e-308);
  EXPECT_EQ(j["contact"]["slide_height_m"].get<double>(), 4.9e-324);
}

}  // namespace
}  // namespace stepgraph
