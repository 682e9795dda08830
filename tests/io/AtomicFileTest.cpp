// The one atomic writer and the guarded reader (AtomicFile.h): what outputs may replace
// (regular files; symlinks written through; never devices, FIFOs or folders), modes kept,
// output sets written as one unit, outputs that would destroy inputs refused, and inputs that
// are not regular files or too big refused before reading.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

namespace fs = std::filesystem;
using test::readText;

unsigned modeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return static_cast<unsigned>(st.st_mode & 07777);
}

// No temporary file is left behind (hidden names starting with '.').
// Temporary files anywhere below `dir`, and output-set folders that no link names (a set
// written halfway).
int leftovers(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().filename().string().find(".tmp-") != std::string::npos;
  const fs::path sets = dir / kOutputSetFolder / "sets";
  if (fs::is_directory(sets)) {
    const fs::path current = fs::read_symlink(dir / kOutputSetFolder / "current").filename();
    for (const auto& e : fs::directory_iterator(sets)) n += e.path().filename() != current;
  }
  return n;
}

TEST(AtomicFile, ReplacesAFileAndKeepsItsMode) {
  const fs::path dir = test::tempDir();
  const fs::path f = dir / "out.txt";
  writeFileAtomic(f, "one");
  ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
  writeFileAtomic(f, "two");
  EXPECT_EQ(readText(f), "two");
  EXPECT_EQ(modeOf(f), 0640u) << "the replaced file keeps its permission bits";
  ASSERT_EQ(::chmod(f.c_str(), 0755), 0);
  writeFileAtomic(f, "three");
  EXPECT_EQ(modeOf(f), 0755u);
  EXPECT_EQ(leftovers(dir), 0);
}

TEST(AtomicFile, WritesThroughASymlinkAndKeepsTheLink) {
  const fs::path dir = test::tempDir();
  fs::create_directories(dir / "real");
  writeFileAtomic(dir / "real" / "target.bvh", "old");
  ASSERT_EQ(::chmod((dir / "real" / "target.bvh").c_str(), 0600), 0);
  fs::create_symlink("real/target.bvh", dir / "link.bvh");
  writeFileAtomic(dir / "link.bvh", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.bvh")) << "the link stays a link";
  EXPECT_EQ(readText(dir / "real" / "target.bvh"), "new") << "its target is what is replaced";
  EXPECT_EQ(modeOf(dir / "real" / "target.bvh"), 0600u);
  EXPECT_EQ(leftovers(dir / "real"), 0);
}

TEST(AtomicFile, RefusesDanglingLinksFoldersAndFifos) {
  const fs::path dir = test::tempDir();
  fs::create_symlink("nowhere/missing.bvh", dir / "dangling.bvh");
  EXPECT_THROW(writeFileAtomic(dir / "dangling.bvh", "x"), OutputError);
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.bvh"));
  fs::create_directories(dir / "folder");
  EXPECT_THROW(writeFileAtomic(dir / "folder", "x"), OutputError);
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  try {
    writeFileAtomic(dir / "pipe", "x");
    FAIL() << "a FIFO must not be replaced";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("a FIFO"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find((dir / "pipe").string()), std::string::npos);
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe")) << "still a FIFO";
  EXPECT_EQ(leftovers(dir), 0);
}

TEST(AtomicFile, RefusesToReplaceADeviceNode) {
  // `--out /dev/null` as root replaced the device with a regular file. A device node of our
  // own (root only: mknod) stands in for /dev/null, so that a regression cannot break the
  // machine's.
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  const fs::path dir = test::tempDir();
  const fs::path node = dir / "null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    GTEST_SKIP() << "mknod not permitted here";
  }
  try {
    writeFileAtomic(node, "x");
    FAIL() << "a device must not be replaced";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("a character device"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file(node));
  fs::create_symlink(node, dir / "to-null");
  EXPECT_THROW(writeFileAtomic(dir / "to-null", "x"), OutputError);
  EXPECT_TRUE(fs::is_character_file(node));
}

TEST(AtomicFile, ALibraryMayWriteTheTemporaryPathItself) {
  const fs::path dir = test::tempDir();
  AtomicFile out(dir / "figure.svg");
  EXPECT_EQ(out.temporaryPath().extension(), ".svg") << "exporters pick formats by extension";
  EXPECT_EQ(out.temporaryPath().parent_path(), dir);
  std::ofstream(out.temporaryPath()) << "<svg/>";
  out.commit();
  EXPECT_EQ(readText(dir / "figure.svg"), "<svg/>");
  {
    AtomicFile abandoned(dir / "figure.svg");
    abandoned.write("half");
  }  // no commit: the old file stays, the temporary goes
  EXPECT_EQ(readText(dir / "figure.svg"), "<svg/>");
  EXPECT_EQ(leftovers(dir), 0);
}

TEST(ReadFileText, OnlyRegularFilesWithinTheSizeLimit) {
  const fs::path dir = test::tempDir();
  ASSERT_EQ(::mkfifo((dir / "pipe.bvh").c_str(), 0600), 0);
  try {
    (void)readFileText(dir / "pipe.bvh");  // used to block forever
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), (dir / "pipe.bvh").string());
    EXPECT_NE(e.message().find("FIFO"), std::string::npos) << e.what();
  }
  fs::create_symlink("/dev/zero", dir / "zero.bvh");
  try {
    (void)readFileText(dir / "zero.bvh");  // used to read until bad_alloc
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find("character device"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)readFileText(dir), ParseError);
  writeFileAtomic(dir / "big.bvh", std::string(100, 'x'));
  Limits small;
  small.fileBytes = 99;
  {
    const ScopedLimits scoped(small);
    try {
      (void)readFileText(dir / "big.bvh");
      FAIL();
    } catch (const ParseError& e) {
      EXPECT_NE(e.message().find("--limit file_bytes="), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(readFileText(dir / "big.bvh").size(), 100u);
}

std::vector<OutputFile> set(const std::string& tag) {
  return {OutputFile::bytes("lookup.json", "{\"" + tag + "\": 1}"),
          OutputFile::bytes("steps.csv", tag + " steps"),
          OutputFile::bytes("report.md", "# " + tag)};
}

TEST(FileSet, IsWrittenWithAManifestThatReadersCheck) {
  const fs::path dir = test::tempDir();
  writeFileSet(dir, set("first"));
  EXPECT_EQ(readText(dir / "steps.csv"), "first steps");
  ASSERT_TRUE(fs::exists(dir / kOutputSetManifest));
  EXPECT_NO_THROW(checkOutputSetMember(dir / "lookup.json", readText(dir / "lookup.json")));
  // A member that is not the one the set was written with (a crash between two renames, or an
  // edit) is reported, naming the file and the manifest.
  try {
    checkOutputSetMember(dir / "lookup.json", "{\"other\": 1}");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), (dir / "lookup.json").string());
    EXPECT_NE(e.message().find(kOutputSetManifest), std::string::npos) << e.what();
  }
  // Files the manifest does not list, and folders without one, pass.
  EXPECT_NO_THROW(checkOutputSetMember(dir / "unlisted.json", "x"));
  EXPECT_NO_THROW(checkOutputSetMember(test::tempDir() / "lookup.json", "x"));
  // A member replaced on its own ends the set (its manifest would call it a mix-up).
  writeFileAtomic(dir / "lookup.json", "{\"saved\": 1}");
  EXPECT_FALSE(fs::exists(dir / kOutputSetManifest));
  EXPECT_NO_THROW(checkOutputSetMember(dir / "lookup.json", "{\"saved\": 1}"));
}

TEST(FileSet, AFailureWhileStagingLeavesThePreviousSetUnchanged) {
  const fs::path dir = test::tempDir();
  writeFileSet(dir, set("first"));
  const std::string manifest = readText(dir / kOutputSetManifest);
  std::vector<OutputFile> files = set("second");
  // The last file fails while being written (as a full disk would, after the others were
  // staged): nothing of the second set may appear.
  files.push_back({"clips.bin", [](AtomicFile& f) {
                     f.write("partial");
                     throw OutputError("cannot write clips.bin: No space left on device");
                   }});
  EXPECT_THROW(writeFileSet(dir, files), OutputError);
  EXPECT_EQ(readText(dir / "lookup.json"), "{\"first\": 1}");
  EXPECT_EQ(readText(dir / "steps.csv"), "first steps");
  EXPECT_EQ(readText(dir / "report.md"), "# first");
  EXPECT_EQ(readText(dir / kOutputSetManifest), manifest);
  EXPECT_FALSE(fs::exists(dir / "clips.bin"));
  EXPECT_EQ(leftovers(dir), 0) << "the staged temporary files are removed";
}

TEST(FileSet, AFullDiskLeavesThePreviousSetUnchanged) {
  // A real ENOSPC on a 64 KiB tmpfs (root only; skipped where mounts are not permitted).
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  const fs::path dir = test::tempDir() / "small";
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "tmpfs mount not permitted here";
  }
  struct Unmount {
    fs::path dir;
    ~Unmount() { ::umount(dir.c_str()); }
  } unmount{dir};
  writeFileSet(dir, set("first"));
  std::vector<OutputFile> files = set("second");
  files.push_back(OutputFile::bytes("clips.bin", std::string(256 * 1024, 'c')));
  try {
    writeFileSet(dir, files);
    FAIL() << "256 KiB cannot fit a 64 KiB file system";
  } catch (const OutputError& e) {
    // The files are written side by side (writeFileSet): the one the disk refused first is
    // named, clips.bin or a small file written while clips.bin filled the disk.
    const std::string what = e.what();
    EXPECT_NE(what.find("No space left on device"), std::string::npos) << what;
    const bool named = std::any_of(files.begin(), files.end(), [&](const OutputFile& f) {
      return what.find("/" + f.name + ":") != std::string::npos;
    });
    EXPECT_TRUE(named) << what;
  }
  EXPECT_EQ(readText(dir / "lookup.json"), "{\"first\": 1}");
  EXPECT_EQ(readText(dir / "steps.csv"), "first steps");
  EXPECT_NO_THROW(checkOutputSetMember(dir / "lookup.json", readText(dir / "lookup.json")));
  EXPECT_FALSE(fs::exists(dir / "clips.bin"));
  EXPECT_EQ(leftovers(dir), 0);
}

TEST(FileSet, RefusesToReplaceAnInput) {
  const fs::path dir = test::tempDir();
  writeFileAtomic(dir / "takes" / "report.md", "a take someone named report.md");
  fs::create_symlink(dir / "takes", dir / "out");  // --out is the data folder, through a link
  EXPECT_THROW(
      writeFileSet(dir / "out", set("x"), InputList{{dir / "takes" / "report.md"}, {}, {}}),
      OutputError);
  EXPECT_EQ(readText(dir / "takes" / "report.md"), "a take someone named report.md");
  EXPECT_FALSE(fs::exists(dir / "takes" / "lookup.json")) << "refused before anything is written";
}

TEST(RefuseOverwritingInputs, SameFileByAnyNameAndTwoEqualOutputs) {
  const fs::path dir = test::tempDir();
  writeFileAtomic(dir / "lookup.json", "{}");
  fs::create_hard_link(dir / "lookup.json", dir / "hard.json");
  fs::create_symlink("lookup.json", dir / "soft.json");
  fs::create_directories(dir / "sub");
  const std::vector<fs::path> inputs{dir / "lookup.json"};
  for (const fs::path& out : {dir / "lookup.json", dir / "hard.json", dir / "soft.json",
                              dir / "sub" / ".." / "lookup.json"}) {
    try {
      refuseOverwritingInputs({{"--out", out}}, inputs);
      ADD_FAILURE() << out << " is the input";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is the input"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(refuseOverwritingInputs({{"--out", dir / "new.bvh"}}, inputs));
  // --report equal to --out, before either exists.
  EXPECT_THROW(
      refuseOverwritingInputs({{"--out", dir / "x.bvh"}, {"--report", dir / "x.bvh"}}, inputs),
      OutputError);
  EXPECT_NO_THROW(refuseOverwritingInputs({{"--out", dir / "x.bvh"}, {"--report", {}}}, inputs));
  EXPECT_EQ(readText(dir / "lookup.json"), "{}");
}

// A process id that no process has: a child that has exited and been waited for.
pid_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(FileSet, SwitchesAtOnceAndKeepsThePreviousSetForItsReaders) {
  const fs::path dir = test::tempDir();
  writeFileSet(dir, set("first"));
  // The names are links through the current set; the set is a folder of its own.
  EXPECT_TRUE(fs::is_symlink(dir / "lookup.json"));
  EXPECT_EQ(fs::read_symlink(dir / "lookup.json"), fs::path(".stepgraph/current/lookup.json"));
  const fs::path first = outputSetFolderOf(dir / "lookup.json");
  EXPECT_EQ(first.parent_path().filename(), "sets");
  EXPECT_EQ(readText(first / "steps.csv"), "first steps");
  // A reader that resolved the first set keeps reading it whole after the switch.
  writeFileSet(dir, set("second"));
  const fs::path second = outputSetFolderOf(dir / "lookup.json");
  EXPECT_NE(second, first);
  EXPECT_EQ(readText(dir / "steps.csv"), "second steps");
  EXPECT_EQ(readText(first / "steps.csv"), "first steps");
  EXPECT_NO_THROW(checkOutputSetMember(first / "lookup.json", readText(first / "lookup.json")));
  // The next write removes it (older than the previous set).
  writeFileSet(dir, set("third"));
  EXPECT_FALSE(fs::exists(first));
  EXPECT_TRUE(fs::exists(second));
  EXPECT_EQ(leftovers(dir), 1);  // the previous set
}

TEST(FileSet, ReplacesTheFilesOfAnOlderLayoutAndPlantedLinksWithItsLinks) {
  const fs::path dir = test::tempDir();
  // Written by an older stepgraph: regular files and outputs.json in the folder itself.
  writeFileAtomic(dir / "lookup.json", "{\"old\": 1}");
  writeFileAtomic(dir / kOutputSetManifest, "{\"files\": []}");
  // And a link someone planted as report.md: replaced, the file it names untouched.
  writeFileAtomic(dir / "elsewhere" / "secret.conf", "keep me");
  fs::create_symlink(dir / "elsewhere" / "secret.conf", dir / "report.md");
  writeFileSet(dir, set("new"));
  EXPECT_EQ(readText(dir / "elsewhere" / "secret.conf"), "keep me");
  EXPECT_EQ(readText(dir / "report.md"), "# new");
  EXPECT_EQ(readText(dir / "lookup.json"), "{\"new\": 1}");
  for (const char* name : {"lookup.json", "report.md", "steps.csv", kOutputSetManifest})
    EXPECT_TRUE(fs::is_symlink(dir / name)) << name;
  EXPECT_NO_THROW(checkOutputSetMember(dir / "lookup.json", readText(dir / "lookup.json")));
  // Written on its own, a member replaces its link (not the set's file) and ends the set.
  const fs::path set = outputSetFolderOf(dir / "lookup.json");
  writeFileAtomic(dir / "lookup.json", "{\"saved\": 1}");
  EXPECT_FALSE(fs::is_symlink(dir / "lookup.json"));
  EXPECT_EQ(readText(set / "lookup.json"), "{\"new\": 1}");
  EXPECT_FALSE(fs::exists(dir / kOutputSetManifest));
}

TEST(FileSet, WhatDeadWritersLeftIsRemovedAndLiveWritersAreLeftAlone) {
  const fs::path dir = test::tempDir();
  writeFileSet(dir, set("first"));
  const std::string dead = std::to_string(deadPid());
  const std::string live = std::to_string(::getppid());  // a process that runs
  writeFileAtomic(dir / ("x" + dead), "");
  fs::rename(dir / ("x" + dead), dir / (".report.tmp-" + dead + "-0.md"));
  writeFileAtomic(dir / ("y" + live), "");
  fs::rename(dir / ("y" + live), dir / (".report.tmp-" + live + "-0.md"));
  const fs::path sets = dir / kOutputSetFolder / "sets";
  fs::create_directories(sets / ("20260101T000000Z-" + dead + "-0"));
  fs::create_directories(sets / ("20260101T000000Z-" + live + "-0"));
  writeFileSet(dir, set("second"));
  EXPECT_FALSE(fs::exists(dir / (".report.tmp-" + dead + "-0.md")));
  EXPECT_TRUE(fs::exists(dir / (".report.tmp-" + live + "-0.md")));
  EXPECT_FALSE(fs::exists(sets / ("20260101T000000Z-" + dead + "-0")));
  EXPECT_TRUE(fs::exists(sets / ("20260101T000000Z-" + live + "-0")));
  // A single file's temporaries are cleaned the same way, in its folder.
  fs::create_directories(dir / "single");
  writeFileAtomic(dir / "single" / ("z" + dead), "");
  fs::rename(dir / "single" / ("z" + dead), dir / "single" / (".out.tmp-" + dead + "-3.bvh"));
  writeFileAtomic(dir / "single" / "out.bvh", "bvh");
  EXPECT_FALSE(fs::exists(dir / "single" / (".out.tmp-" + dead + "-3.bvh")));
}

// Root must not write through a link another user planted (the kernel's fs.protected_symlinks
// does it only in sticky world-writable folders). Needs root to give a link away.
TEST(AtomicFile, RefusesToWriteThroughALinkAnotherUserOwns) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a link to another user needs root";
  const fs::path dir = test::tempDir();
  writeFileAtomic(dir / "root-only.conf", "secret");
  ASSERT_EQ(::chmod((dir / "root-only.conf").c_str(), 0600), 0);
  fs::create_symlink(dir / "root-only.conf", dir / "result.bvh");
  ASSERT_EQ(::lchown((dir / "result.bvh").c_str(), 12345, 12345), 0);
  try {
    writeFileAtomic(dir / "result.bvh", "HIERARCHY");
    ADD_FAILURE() << "wrote through a foreign link";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("owned by another user (uid 12345)"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--write-through-foreign-links"), std::string::npos);
  }
  EXPECT_EQ(readText(dir / "root-only.conf"), "secret");
  // A foreign link higher up the path (the output folder itself) is refused too.
  fs::create_directories(dir / "real");
  fs::create_symlink(dir / "real", dir / "shared");
  ASSERT_EQ(::lchown((dir / "shared").c_str(), 12345, 12345), 0);
  EXPECT_THROW(writeFileAtomic(dir / "shared" / "out.bvh", "x"), OutputError);
  EXPECT_THROW(writeFileSet(dir / "shared", set("x")), OutputError);
  EXPECT_FALSE(fs::exists(dir / "real" / "lookup.json"));
  // Allowed when asked; the caller's own links are followed as before.
  FilePolicy allow;
  allow.writeThroughForeignLinks = true;
  setFilePolicy(allow);
  EXPECT_NO_THROW(writeFileAtomic(dir / "shared" / "out.bvh", "x"));
  setFilePolicy(FilePolicy{});
  fs::create_symlink(dir / "real", dir / "mine");
  EXPECT_NO_THROW(writeFileAtomic(dir / "mine" / "own.bvh", "y"));
}

}  // namespace
}  // namespace stepgraph::io
