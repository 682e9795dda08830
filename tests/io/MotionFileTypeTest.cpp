// "Is this a motion file?": one answer (io::isTakeFile), the extensions it accepts listed once
// (io::takeFileExtensions, which the studio's open dialog shows), and the loader's refusal of
// any other naming every type it reads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "stepgraph/io/MotionIO.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {
namespace {

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

TEST(MotionFileType, TheListedExtensionsAreTakesInAnyCase) {
  const std::vector<std::string>& known = takeFileExtensions();
  for (const char* expected : {".bvh", ".amc", ".c3d"})
    EXPECT_NE(std::find(known.begin(), known.end(), expected), known.end()) << expected;
  for (const std::string& extension : known) {
    EXPECT_TRUE(isTakeFile("cmu/01/01_01" + extension)) << extension;
    EXPECT_TRUE(isTakeFile("cmu/01/01_01" + upper(extension))) << extension;
  }
}

TEST(MotionFileType, ManifestsSkeletonsFoldersAndLookalikesAreNot) {
  for (const char* path : {"MANIFEST.tsv", "cmu/01/01.asf", "cmu_bvh", "bvh", "take.bvh.json",
                           "lookup.json", "take.bvhx", ""})
    EXPECT_FALSE(isTakeFile(path)) << path;
}

TEST(MotionFileType, TheLoaderRefusesAnyOtherTypeNamingEveryTypeItReads) {
  try {
    loadMotion("notes.txt");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("notes.txt"), std::string::npos) << what;
    for (const char* type : {".bvh", ".amc", ".asf", ".c3d"})
      EXPECT_NE(what.find(type), std::string::npos) << type << " in: " << what;
  }
}

}  // namespace
}  // namespace stepgraph::io
