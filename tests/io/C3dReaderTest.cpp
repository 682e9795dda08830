// The C3D reader on constructed files (C3dTestWriter.h): each number format and each quirk of
// the format description and of real writers, and the errors for malformed files.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "C3dTestWriter.h"
#include "TestData.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/C3d.h"
#include "stepgraph/io/MotionIO.h"

namespace stepgraph {
namespace {

using test::C3dWriter;
using Cpu = C3dWriter::Cpu;

// Three markers over four frames; LTOE invalid at frame 2 (negative residual), RHEE at the
// origin in frame 3 (absent, valid residual).
C3dWriter walk(Cpu cpu = Cpu::Intel, bool floats = true) {
  C3dWriter w(cpu, floats);
  w.labels = {"LHEE", "LTOE", "RHEE"};
  w.rateHz = 120.0;
  w.scale = floats ? -0.1 : 0.1;
  for (int f = 0; f < 4; ++f) {
    std::vector<C3dWriter::Point> row = {{100.0 + f, 200.5, 30.0, 0},
                                         {250.0, -120.25 + 10 * f, 40.0, 3},
                                         {-500.0, 800.0, 1000.0 + f, 0}};
    if (f == 2) row[1].residual = -1;
    if (f == 3) row[2] = {0, 0, 0, 0};
    w.frames.push_back(row);
  }
  return w;
}

io::C3dFile read(C3dWriter& w, const io::C3dReadOptions& options = {}) {
  return io::readC3dBytes(w.bytes(), "made.c3d", options);
}

TEST(C3dReader, ReadsMarkersInMetresWithValidity) {
  C3dWriter w = walk();
  const io::C3dFile f = read(w);
  const MarkerTake& t = f.take;
  EXPECT_EQ(f.info.processor, "Intel");
  EXPECT_EQ(f.info.storage, "float");
  ASSERT_EQ(t.pointCount(), 3);
  ASSERT_EQ(t.frameCount(), 4);
  EXPECT_DOUBLE_EQ(t.rateHz(), 120.0);
  EXPECT_EQ(t.firstFileFrame(), 1);
  EXPECT_EQ(t.point(0).label, "LHEE");
  EXPECT_EQ(t.source.unitsChoice, "declared");
  EXPECT_DOUBLE_EQ(t.source.unitScaleM, 0.001);
  EXPECT_NEAR(t.position(1, 0).x(), 0.101, 1e-9);
  EXPECT_NEAR(t.position(1, 1).y(), -0.11025, 1e-9);
  EXPECT_TRUE(t.valid(0, 0));   // residual 0 is a valid sample
  EXPECT_FALSE(t.valid(2, 1));  // negative residual
  EXPECT_TRUE(t.valid(3, 1));
  EXPECT_FALSE(t.valid(3, 2));  // at the origin: absent
  EXPECT_EQ(t.validFrameCount(2), 3);
  // Residual word 3: its low byte times |POINT:SCALE| (0.1 mm), in metres.
  EXPECT_NEAR(t.residual(0, 1), 3 * 0.1 * 0.001, 1e-9);
  EXPECT_EQ(t.findPoint("ltoe"), 1);
  EXPECT_EQ(t.findPoint("nothing"), -1);
}

// The same take in the three processor formats and both storages reads alike: floats
// bit-identical, int16 within one quantisation step (POINT:SCALE) of the value written.
TEST(C3dReader, SixVariantsReadAlike) {
  C3dWriter reference = walk(Cpu::Intel, true);
  const MarkerTake base = read(reference).take;
  for (const Cpu cpu : {Cpu::Intel, Cpu::Dec, Cpu::Mips}) {
    for (const bool floats : {true, false}) {
      C3dWriter w = walk(cpu, floats);
      const io::C3dFile f = read(w);
      const MarkerTake& t = f.take;
      SCOPED_TRACE(f.info.processor + " " + f.info.storage);
      ASSERT_EQ(t.frameCount(), base.frameCount());
      EXPECT_EQ(f.info.storage, floats ? "float" : "int16");
      EXPECT_DOUBLE_EQ(t.rateHz(), 120.0);
      for (int fr = 0; fr < t.frameCount(); ++fr) {
        for (int p = 0; p < t.pointCount(); ++p) {
          EXPECT_EQ(t.valid(fr, p), base.valid(fr, p));
          if (!base.valid(fr, p)) continue;
          for (int k = 0; k < 3; ++k) {
            if (floats) {
              EXPECT_EQ(t.position(fr, p)[k], base.position(fr, p)[k]);
            } else {
              EXPECT_NEAR(t.position(fr, p)[k], base.position(fr, p)[k], 0.1 * 0.001 + 1e-12);
            }
          }
        }
      }
    }
  }
}

TEST(C3dReader, VaxFloatsOfEveryMagnitude) {
  for (const double v : {0.0, 1.0, -1.0, 0.25, 1e-30, -3.5e30, 1234.5678, 1e38}) {
    C3dWriter w(Cpu::Dec, true);
    w.labels = {"A", "B", "C"};
    w.frames = {{{v, 1, 1, 0}, {2, 2, 2, 0}, {3, 3, 3, 0}}};
    w.units = "m";
    io::C3dReadOptions o;
    o.unitScaleM = 1.0;  // no unit plausibility for these numbers
    C3dWriter copy = w;
    if (std::abs(v) > 1e9) {
      EXPECT_THROW(read(copy, o), io::ParseError) << v;  // beyond value_magnitude
      continue;
    }
    const MarkerTake t = read(copy, o).take;
    EXPECT_EQ(t.position(0, 0).x(), static_cast<double>(static_cast<float>(v))) << v;
  }
}

TEST(C3dReader, FollowsAnOffsetWithSwappedBytes) {
  C3dWriter w = walk(Cpu::Mips, true);
  const int g = w.pointGroup();
  w.text(g, "DESCRIPTIONS", "swapped offset follows");
  w.swapOffsetOf = "DESCRIPTIONS";
  const io::C3dFile f = read(w);
  EXPECT_EQ(f.take.pointCount(), 3);
  EXPECT_EQ(f.take.point(2).label, "RHEE");  // read after the swapped record
  bool noted = false;
  for (const auto& n : f.take.source.notes)
    noted = noted || n.find("bytes swapped") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(C3dReader, RecordWithoutDescriptionLengthByte) {
  C3dWriter w = walk();
  const int g = w.pointGroup();
  w.text(g, "X_SCREEN", "+X");
  w.noDescriptionByteOf = "X_SCREEN";
  const io::C3dFile f = read(w);
  EXPECT_EQ(f.take.pointCount(), 3);
  EXPECT_EQ(f.take.point(0).label, "LHEE");
  bool noted = false;
  for (const auto& n : f.take.source.notes)
    noted = noted || n.find("no description length byte") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(C3dReader, GroupWithoutRecordAndSharedGroupNames) {
  C3dWriter w = walk();
  w.pointGroup();
  // A parameter of group 9, which has no record; and a second group named POINT holding the
  // point labels' descriptions.
  w.ints(9, "ORPHAN", {1, 2}, false);
  const int second = w.group("POINT");
  w.texts(second, "DESCRIPTIONS", {"left heel", "left toe", "right heel"}, 12);
  const io::C3dFile f = read(w);
  EXPECT_EQ(f.take.point(1).description, "left toe");
  int noted = 0;
  for (const auto& n : f.take.source.notes) {
    noted += n.find("no group record") != std::string::npos;
    noted += n.find("two groups are named 'POINT'") != std::string::npos;
  }
  EXPECT_EQ(noted, 2);
}

TEST(C3dReader, ZeroDimensionsAreEmptyParameters) {
  C3dWriter w = walk();
  const int g = w.pointGroup();
  w.param(g, "MOVIE_ID", -1, {32, 0}, "");
  w.param(g, "LABELS2", -1, {4, 0}, "");
  const int e = w.group("EVENT");
  w.param(e, "TIMES", 4, {2, 0}, "");
  w.ints(e, "USED", {0}, true);
  const io::C3dFile f = read(w);
  EXPECT_EQ(f.take.pointCount(), 3);
  EXPECT_TRUE(f.take.events.empty());
}

// POINT:USED, FRAMES and DATA_START are unsigned 16-bit words: 40000 frames is not -25536.
TEST(C3dReader, UnsignedFrameAndPointCounts) {
  C3dWriter w(Cpu::Intel, false);
  w.labels = {"A"};
  w.scale = 1.0;
  w.units = "mm";
  for (int f = 0; f < 40000; ++f) w.frames.push_back({{100.0 + f % 100, 200, 300, 0}});
  w.labels.push_back("B");
  w.labels.push_back("C");
  for (auto& row : w.frames) {
    row.push_back({-300, 100, 900, 0});
    row.push_back({500, -600, 1200, 0});
  }
  const io::C3dFile f = read(w);
  EXPECT_EQ(f.take.frameCount(), 40000);
  EXPECT_EQ(f.info.declaredFrames, 40000);
  EXPECT_NEAR(f.take.position(39999, 0).x(), 0.199, 1e-12);
}

TEST(C3dReader, LabelsPast255PointsContinueInLabels2) {
  C3dWriter w;
  w.writeStandardPoint = true;
  const int g = w.pointGroup();
  std::vector<std::string> first, second;
  std::vector<C3dWriter::Point> row;
  for (int i = 0; i < 300; ++i) {
    w.labels.push_back("M" + std::to_string(i));
    (i < 255 ? first : second).push_back("M" + std::to_string(i));
    row.push_back({100.0 + i, 200, 300, 0});
  }
  w.frames = {row, row};
  // LABELS is not written by the writer past 255 points: give LABELS and LABELS2 by hand.
  w.texts(g, "LABELS", first, 4);
  w.texts(g, "LABELS2", second, 4);
  const io::C3dFile f = read(w);
  ASSERT_EQ(f.take.pointCount(), 300);
  EXPECT_EQ(f.take.point(254).label, "M254");
  EXPECT_EQ(f.take.point(255).label, "M255");
  EXPECT_EQ(f.take.point(299).label, "M299");
}

TEST(C3dReader, LongFrameCounts) {
  auto longTake = [](int frames) {
    C3dWriter w(Cpu::Intel, false);
    w.labels = {"A", "B", "C"};
    w.scale = 1.0;
    for (int f = 0; f < frames; ++f)
      w.frames.push_back({{100, 200, 300, 0}, {-400, 300, 900, 0}, {0, 700, 1200, 0}});
    return w;
  };
  // POINT:FRAMES as a float.
  {
    C3dWriter w = longTake(70000);
    w.writeStandardPoint = true;
    const int g = w.pointGroup();
    w.floatsParam(g, "FRAMES", {70000.0}, {});  // read before the standard (wrapped) one
    const io::C3dFile f = read(w);
    EXPECT_EQ(f.take.frameCount(), 70000);
  }
  // POINT:LONG_FRAMES.
  {
    C3dWriter w = longTake(70000);
    w.floatsParam(w.pointGroup(), "LONG_FRAMES", {70000.0}, {});
    EXPECT_EQ(read(w).take.frameCount(), 70000);
  }
  // TRIAL:ACTUAL_START_FIELD / END_FIELD: 32-bit, low word first; the first frame too.
  {
    C3dWriter w = longTake(70000);
    w.firstFrame = 100000;  // the header's 16-bit word wraps
    const int trial = w.group("TRIAL");
    w.ints(trial, "ACTUAL_START_FIELD", {100000 & 0xFFFF, 100000 >> 16}, false);
    w.ints(trial, "ACTUAL_END_FIELD", {169999 & 0xFFFF, 169999 >> 16}, false);
    const io::C3dFile f = read(w);
    EXPECT_EQ(f.take.frameCount(), 70000);
    EXPECT_EQ(f.take.firstFileFrame(), 100000);
  }
}

TEST(C3dReader, NeverMoreFramesThanTheFileHolds) {
  C3dWriter w = walk();
  const int g = w.pointGroup();
  w.ints(g, "FRAMES", {1149}, true);  // found before the standard one
  const io::C3dFile f = read(w);
  EXPECT_EQ(f.info.declaredFrames, 1149);
  EXPECT_EQ(f.take.frameCount(), 4);
  bool warned = false;
  for (const auto& w2 : f.take.source.warnings)
    warned = warned || (w2.find("declares 1149 frames but its data holds") != std::string::npos &&
                        w2.find("zero padding): read 4") != std::string::npos);
  EXPECT_TRUE(warned);
}

TEST(C3dReader, FirstFramesOtherThanOneAndEventFrames) {
  for (const int first : {0, 1, 705}) {
    C3dWriter w = walk();
    w.firstFrame = first;
    w.rateHz = 200.0;
    const int e = w.group("EVENT");
    w.ints(e, "USED", {2}, true);
    w.texts(e, "LABELS", {"Foot Strike", "Foot Off"}, 12);
    w.texts(e, "CONTEXTS", {"Left", "Right"}, 8);
    // (minutes, seconds) pairs: 3.5 s and 1 min 0.01 s.
    w.floatsParam(e, "TIMES", {0.0, 3.5, 1.0, 0.01}, {2, 2});
    const MarkerTake t = read(w).take;
    EXPECT_EQ(t.firstFileFrame(), first);
    ASSERT_EQ(t.events.size(), 2u);
    // Time 0 is frame 1 whatever the first stored frame: 3.5 s at 200 Hz is frame 701.
    EXPECT_EQ(t.events[0].fileFrame, 701);
    EXPECT_EQ(t.events[0].side, EventSide::Left);
    EXPECT_EQ(t.events[0].kind, GaitEventKind::FootStrike);
    EXPECT_NEAR(t.events[1].timeS, 60.01, 1e-4);
    EXPECT_EQ(t.events[1].fileFrame, 12003);
    EXPECT_EQ(t.events[1].kind, GaitEventKind::FootOff);
    EXPECT_EQ(t.events[1].side, EventSide::Right);
  }
}

TEST(C3dReader, HeaderEvents) {
  C3dWriter w = walk();
  w.rateHz = 50.0;
  w.headerEvents = {{0.38f, "RHS"}, {0.92f, "RTO"}, {1.2f, "STOP"}};
  const MarkerTake t = read(w).take;
  ASSERT_EQ(t.events.size(), 3u);
  EXPECT_TRUE(t.events[0].fromHeader);
  EXPECT_EQ(t.events[0].label, "RHS");
  EXPECT_EQ(t.events[0].fileFrame, 20);
  EXPECT_EQ(t.events[0].side, EventSide::Right);
  EXPECT_EQ(t.events[0].kind, GaitEventKind::FootStrike);
  EXPECT_EQ(t.events[1].kind, GaitEventKind::FootOff);
  EXPECT_EQ(t.events[2].kind, GaitEventKind::Other);
}

TEST(C3dReader, Units) {
  auto withUnits = [](const std::string& units, double scaleToMm) {
    C3dWriter w = walk();
    w.units = units;
    for (auto& row : w.frames) {
      for (auto& p : row) {
        if (p.x == 0 && p.y == 0 && p.z == 0) continue;
        p.x *= scaleToMm;
        p.y *= scaleToMm;
        p.z *= scaleToMm;
      }
    }
    return w;
  };
  {
    C3dWriter w = withUnits("m", 0.001);  // metres, correctly declared
    const MarkerTake t = read(w).take;
    EXPECT_DOUBLE_EQ(t.source.unitScaleM, 1.0);
    EXPECT_EQ(t.source.unitsChoice, "declared");
    EXPECT_NEAR(t.position(0, 0).x(), 0.1, 1e-7);
  }
  {
    C3dWriter w = withUnits("cm", 0.1);
    const MarkerTake t = read(w).take;
    EXPECT_DOUBLE_EQ(t.source.unitScaleM, 0.01);
    EXPECT_NEAR(t.position(0, 0).x(), 0.1, 1e-7);
  }
  {
    // "m" truncated from "mm": the markers would span a kilometre; read as mm, with a warning.
    C3dWriter w = withUnits("m", 1.0);
    const MarkerTake t = read(w).take;
    EXPECT_DOUBLE_EQ(t.source.unitScaleM, 0.001);
    EXPECT_EQ(t.source.unitsChoice, "guessed");
    ASSERT_FALSE(t.source.warnings.empty());
    EXPECT_NE(t.source.warnings.front().find("read as mm"), std::string::npos);
  }
  {
    C3dWriter w = withUnits("", 1.0);  // missing: mm, the custom, with a warning
    const MarkerTake t = read(w).take;
    EXPECT_DOUBLE_EQ(t.source.unitScaleM, 0.001);
    EXPECT_EQ(t.source.unitsChoice, "guessed");
    EXPECT_FALSE(t.source.warnings.empty());
  }
  {
    // One unit per point.
    C3dWriter w = withUnits("", 1.0);
    w.texts(w.pointGroup(), "UNITS", {"mm", "mm", "mm"}, 4);
    const MarkerTake t = read(w).take;
    EXPECT_EQ(t.source.unitsChoice, "declared");
    EXPECT_EQ(t.point(2).fileUnit, "mm");
    EXPECT_NEAR(t.position(0, 2).z(), 1.0, 1e-9);
  }
  {
    io::C3dReadOptions o;
    o.unitScaleM = 0.01;
    C3dWriter w = walk();
    const MarkerTake t = read(w, o).take;
    EXPECT_EQ(t.source.unitsChoice, "override");
    EXPECT_NEAR(t.position(0, 0).x(), 1.0, 1e-9);
  }
}

TEST(C3dReader, SubjectPrefixesAndModelOutputs) {
  C3dWriter w = walk();
  w.labels = {"liu:LHEE", "liu:LTOE", "liu:LKneeAngles"};
  const int s = w.group("SUBJECTS");
  w.texts(s, "NAMES", {"liu"}, 8);
  w.texts(s, "LABEL_PREFIXES", {"liu:"}, 8);
  const int g = w.pointGroup();
  w.texts(g, "ANGLES", {"liu:LKneeAngles"}, 20);
  w.text(g, "ANGLE_UNITS", "deg");
  const MarkerTake t = read(w).take;
  EXPECT_EQ(t.point(0).name, "LHEE");
  EXPECT_EQ(t.point(0).subject, "liu");
  EXPECT_EQ(t.point(2).kind, PointKind::Angle);
  EXPECT_EQ(t.point(2).fileUnit, "deg");
  EXPECT_DOUBLE_EQ(t.position(0, 2).z(), 1000.0);  // model outputs keep their unit
  EXPECT_EQ(t.markerIndices(), (std::vector<int>{0, 1}));
  EXPECT_EQ(t.findPoint("LHEE"), 0);
  ASSERT_EQ(t.subjects.size(), 1u);
  EXPECT_EQ(t.subjects[0], "liu");
}

TEST(C3dReader, AnalogConvertedOrSkipped) {
  for (const bool floats : {false, true}) {
    C3dWriter w = walk(Cpu::Intel, floats);
    w.analogValuesPerFrame = 4;  // 2 channels x 2 samples
    w.analogSamplesPerFrame = 2;
    for (int f = 0; f < 4; ++f) w.analog.push_back({2048.0 + f, 100, 2049.0 + f, -100});
    const int a = w.group("ANALOG");
    w.ints(a, "USED", {2}, true);
    w.texts(a, "LABELS", {"FZ1", "EMG"}, 4);
    w.texts(a, "UNITS", {"N", "V"}, 2);
    w.floatsParam(a, "SCALE", {0.5, 2.0}, {2});
    w.ints(a, "OFFSET", {2048, 0}, false);
    w.floatsParam(a, "GEN_SCALE", {0.25}, {});
    w.floatsParam(a, "RATE", {240.0}, {});
    io::C3dFile f = read(w);
    const AnalogSummary& an = f.take.analog;
    ASSERT_TRUE(an.read);
    ASSERT_EQ(an.channels.size(), 2u);
    EXPECT_EQ(an.samplesPerFrame, 2);
    EXPECT_DOUBLE_EQ(an.rateHz, 240.0);
    // Frame 1, sample 0 of FZ1: (2049 - 2048) * 0.5 * 0.25; sample 1 of EMG: (-100) * 2 * 0.25.
    EXPECT_FLOAT_EQ(an.samples[0][2], 0.125f);
    EXPECT_FLOAT_EQ(an.samples[1][3], -50.0f);
    EXPECT_DOUBLE_EQ(an.channels[0].maxValue, (2052.0 - 2048) * 0.5 * 0.25);
    // The points after the analog values of frame 0 are still read right.
    EXPECT_NEAR(f.take.position(3, 0).x(), 0.103, 1e-6);
    io::C3dReadOptions skip;
    skip.readAnalog = false;
    f = read(w, skip);
    EXPECT_FALSE(f.take.analog.read);
    EXPECT_TRUE(f.take.analog.samples.empty());
    EXPECT_EQ(f.take.analog.channels.size(), 2u);
    EXPECT_NEAR(f.take.position(3, 0).x(), 0.103, 1e-6);
  }
}

TEST(C3dReader, UnsignedAnalog) {
  C3dWriter w = walk(Cpu::Intel, false);
  w.analogValuesPerFrame = 1;
  w.analogSamplesPerFrame = 1;
  for (int f = 0; f < 4; ++f) w.analog.push_back({static_cast<double>(static_cast<short>(40000))});
  const int a = w.group("ANALOG");
  w.ints(a, "USED", {1}, true);
  w.text(a, "FORMAT", "UNSIGNED");
  w.ints(a, "OFFSET", {static_cast<short>(32768)}, false);
  const MarkerTake t = read(w).take;
  EXPECT_FLOAT_EQ(t.analog.samples[0][0], 40000.0f - 32768.0f);
}

std::string errorOf(const std::string& bytes, const io::C3dReadOptions& options = {}) {
  try {
    io::readC3dBytes(bytes, "bad.c3d", options);
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(C3dReader, ErrorsNameTheFileAndTheByte) {
  C3dWriter w = walk();
  std::string good = w.bytes();
  EXPECT_NE(errorOf(good.substr(0, 100)).find("bad.c3d: at byte 0: the file is 100 bytes"),
            std::string::npos);
  std::string notC3d = good;
  notC3d[1] = 'X';
  EXPECT_NE(errorOf(notC3d).find("at byte 1: byte 1 is 88, not 80"), std::string::npos);
  std::string badProcessor = good;
  badProcessor[512 + 3] = 99;
  EXPECT_NE(errorOf(badProcessor).find("at byte 515: processor type 99"), std::string::npos);
  // Cut inside the data: nothing complete to read.
  const size_t dataAt = (static_cast<unsigned char>(good[16]) - 1) * 512u;
  EXPECT_NE(errorOf(good.substr(0, dataAt + 10)).find("holds no complete frame"),
            std::string::npos);
  // A valid sample that is not a number.
  C3dWriter nan = walk();
  nan.frames[1][0].x = std::nan("");
  const std::string e = errorOf(nan.bytes());
  EXPECT_NE(e.find("point 'LHEE' at frame 2 is (nan"), std::string::npos) << e;
  EXPECT_NE(e.find("at byte " + std::to_string(dataAt + 48)), std::string::npos) << e;
  // ... is fine when its residual marks it invalid.
  nan.frames[1][0].residual = -1;
  EXPECT_EQ(errorOf(nan.bytes()), "");
}

// Counts stored as floats where integers belong (NaN, 1e30, negative) are refused or bounded,
// never converted past their type (the fuzzer's UBSan build would abort on that).
TEST(C3dReader, CountsOfAnyTypeAreBoundedNotCast) {
  for (const double bad : {std::nan(""), 1e30, -5.0}) {
    for (const char* name : {"USED", "DATA_START"}) {
      C3dWriter w = walk();
      w.floatsParam(w.pointGroup(), name, {bad}, {});  // found before the standard one
      const int a = w.group("ANALOG");
      w.floatsParam(a, "USED", {bad}, {});
      const int e = w.group("EVENT");
      w.floatsParam(e, "USED", {bad}, {});
      w.floatsParam(e, "TIMES", {0.0, 0.01}, {2, 1});
      const int s = w.group("SUBJECTS");
      w.floatsParam(s, "USED", {bad}, {});
      try {
        const io::C3dFile f = io::readC3dBytes(w.bytes(), "counts.c3d");
        EXPECT_EQ(f.take.pointCount(), 3) << name << " " << bad;
      } catch (const io::ParseError& err) {
        EXPECT_NE(std::string(err.what()).find("counts.c3d"), std::string::npos);
      }
    }
  }
}

TEST(C3dReader, NoPointsIsRefusedWithWhatItHolds) {
  C3dWriter w;
  w.analogValuesPerFrame = 2;
  w.analogSamplesPerFrame = 1;
  w.frames.assign(5, {});
  w.analog.assign(5, {1.0, 2.0});
  const int a = w.group("ANALOG");
  w.ints(a, "USED", {2}, true);
  w.floatsParam(a, "RATE", {100.0}, {});
  const std::string e = errorOf(w.bytes());
  EXPECT_NE(e.find("holds no 3D points (POINT:USED 0, only analog data: 2 channels at 100 Hz)"),
            std::string::npos)
      << e;
}

TEST(C3dReader, LimitsAreCheckedBeforeAllocating) {
  C3dWriter w = walk();
  const std::string bytes = w.bytes();
  Limits l;
  l.frames = 3;
  {
    ScopedLimits scoped(l);
    EXPECT_NE(errorOf(bytes).find("4 frames are too many for one take (limit frames = 3"),
              std::string::npos);
  }
  l = Limits{};
  l.joints = 2;
  {
    ScopedLimits scoped(l);
    EXPECT_NE(errorOf(bytes).find("3 points per frame, more than a take may hold"),
              std::string::npos);
  }
  l = Limits{};
  l.motionBytes = 100;
  {
    ScopedLimits scoped(l);
    EXPECT_NE(errorOf(bytes).find("limit motion_bytes"), std::string::npos);
  }
  C3dWriter slow = walk();
  slow.rateHz = 0.0;
  EXPECT_NE(errorOf(slow.bytes()).find("a point rate of 0 Hz"), std::string::npos);
}

// Any prefix of a file and any corruption of its bytes is read or refused with a ParseError:
// never a crash, another exception or an endless loop (the fuzzer does this at scale).
TEST(C3dReader, TruncatedAndCorruptedFilesFailCleanly) {
  C3dWriter w = walk();
  const int e = w.group("EVENT");
  w.ints(e, "USED", {1}, true);
  w.texts(e, "LABELS", {"Foot Strike"}, 12);
  w.floatsParam(e, "TIMES", {0.0, 0.01}, {2, 1});
  const std::string good = w.bytes();
  for (size_t n = 0; n <= good.size(); n += 7) {
    try {
      io::readC3dBytes(good.substr(0, n), "cut.c3d");
    } catch (const io::ParseError&) {
    }
  }
  std::mt19937 random(20);
  std::uniform_int_distribution<size_t> at(0, good.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string bad = good;
    for (int k = 0; k < 4; ++k) bad[at(random)] = static_cast<char>(byte(random));
    try {
      io::readC3dBytes(bad, "flipped.c3d");
    } catch (const io::ParseError&) {
    }
  }
}

TEST(C3dReader, AMarkerSetNoPresetFitsIsRefusedListingItsLabels) {
  // loadMotion turns a C3D file into a marker take's motion (pelvis root, heel and toe feet);
  // a file whose labels fit no preset names the file, what is missing and what it holds.
  C3dWriter w = walk();  // heel and toe markers, no pelvis
  const auto path = test::tempDir() / "no-pelvis.c3d";
  test::writeText(path, w.bytes());
  try {
    io::loadMotion(path);
    FAIL() << "loaded a marker take without pelvis markers";
  } catch (const io::ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no-pelvis.c3d"), std::string::npos) << what;
    EXPECT_NE(what.find("LHEE"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace stepgraph
