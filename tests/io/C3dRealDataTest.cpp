// The C3D reader on the 25 real files of ../shared/c3d (never copied into the repository):
// each loads with the facts its manifest records (processor, storage, points, frames, rates,
// first and last frame, units, events), or is refused where it holds no points; the six
// variants of each c3d.org sample read alike. These tests fail, not skip, under
// STEPGRAPH_REQUIRE_DATA=1.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "TestData.h"
#include "stepgraph/io/C3d.h"

namespace stepgraph {
namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> c3dManifest() {
  std::ifstream in(test::c3dDir() / "MANIFEST.tsv");
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    Row row;
    for (size_t i = 0; i < header.size(); ++i) row[header[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST(C3dRealData, EveryFileLoadsWithItsManifestFacts) {
  STEPGRAPH_REQUIRE_C3D();
  const std::vector<Row> rows = c3dManifest();
  ASSERT_EQ(rows.size(), 25u);
  int loaded = 0, refused = 0;
  for (const Row& row : rows) {
    const std::string file = row.at("file");
    SCOPED_TRACE(file);
    const auto path = test::c3dDir() / file;
    if (row.at("points") == "0") {
      // Force plates only (Kistler): refused, saying what the file holds.
      try {
        io::readC3dFile(path);
        ADD_FAILURE() << "read a file without points";
      } catch (const io::ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("holds no 3D points"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(file), std::string::npos);
        ++refused;
      }
      continue;
    }
    const io::C3dFile c = io::readC3dFile(path);
    const MarkerTake& t = c.take;
    ++loaded;
    const std::string processor = row.at("processor");  // "84 Intel"
    EXPECT_EQ(c.info.processor, processor.substr(processor.find(' ') + 1));
    EXPECT_EQ(c.info.storage, row.at("storage"));
    EXPECT_EQ(t.pointCount(), std::stoi(row.at("points")));
    EXPECT_EQ(t.frameCount(), std::stoi(row.at("frames")));
    EXPECT_DOUBLE_EQ(t.rateHz(), std::stod(row.at("point_rate_hz")));
    const std::string range = row.at("first_last_frame");  // "705-1044"
    EXPECT_EQ(t.firstFileFrame(), std::stoi(range.substr(0, range.find('-'))));
    EXPECT_EQ(t.firstFileFrame() + t.frameCount() - 1,
              std::stoi(range.substr(range.find('-') + 1)));
    EXPECT_EQ(t.source.unitsText.substr(0, 2), row.at("units"));
    EXPECT_DOUBLE_EQ(t.source.unitScaleM, 0.001);
    if (!row.at("analog_channels").empty()) {
      EXPECT_EQ(t.analog.channels.size(), std::stoul(row.at("analog_channels")));
      if (!t.analog.channels.empty()) {
        EXPECT_DOUBLE_EQ(t.analog.rateHz, std::stod(row.at("analog_rate_hz")));
        EXPECT_TRUE(t.analog.read);
      }
    }
    // Events of the EVENT group: "7: LHS x2, ..." or "no" / "EVENT group, 0 used".
    const std::string events = row.at("events");
    const int expected =
        std::isdigit(static_cast<unsigned char>(events[0])) ? std::stoi(events) : 0;
    const auto fromGroup = std::count_if(t.events.begin(), t.events.end(),
                                         [](const TakeEvent& e) { return !e.fromHeader; });
    EXPECT_EQ(fromGroup, expected);
    // Every marker has valid samples; every valid marker sample is a plausible lab position.
    int markersWithData = 0;
    for (const int p : t.markerIndices()) {
      markersWithData += t.validFrameCount(p) > 0;
      for (int f = 0; f < t.frameCount(); ++f) {
        if (t.valid(f, p)) {
          EXPECT_LT(t.position(f, p).norm(), 30.0) << t.point(p).label;
        }
      }
    }
    EXPECT_GT(markersWithData, 0);
  }
  EXPECT_EQ(loaded, 24);
  EXPECT_EQ(refused, 1);
}

// Positions of two reads compared: the largest coordinate difference (m) over the samples
// valid in both, and whether validity agrees.
struct Difference {
  double maxM = 0.0;
  bool sameValidity = true;
  bool sameShape = true;
};

Difference compare(const MarkerTake& a, const MarkerTake& b) {
  Difference d;
  if (a.frameCount() != b.frameCount() || a.pointCount() != b.pointCount()) {
    d.sameShape = false;
    return d;
  }
  for (int f = 0; f < a.frameCount(); ++f) {
    for (int p = 0; p < a.pointCount(); ++p) {
      if (a.valid(f, p) != b.valid(f, p)) d.sameValidity = false;
      if (!a.valid(f, p) || !b.valid(f, p)) continue;
      d.maxM = std::max(d.maxM, (a.position(f, p) - b.position(f, p)).cwiseAbs().maxCoeff());
    }
  }
  return d;
}

void checkVariants(const std::string& folder, const std::vector<std::string>& floats,
                   const std::vector<std::string>& ints) {
  const auto dir = test::c3dDir() / folder;
  const io::C3dFile reference = io::readC3dFile(dir / floats.front());
  for (const std::string& name : floats) {
    const io::C3dFile other = io::readC3dFile(dir / name);
    const Difference d = compare(reference.take, other.take);
    EXPECT_TRUE(d.sameShape) << name;
    EXPECT_TRUE(d.sameValidity) << name;
    EXPECT_EQ(d.maxM, 0.0) << name << ": float variants must be bit-identical";
    std::cout << "  " << folder << "/" << name << " (" << other.info.processor << ", float) vs "
              << floats.front() << ": max difference " << d.maxM << " m\n";
  }
  for (const std::string& name : ints) {
    const io::C3dFile other = io::readC3dFile(dir / name);
    const Difference d = compare(reference.take, other.take);
    // One quantisation step: |POINT:SCALE| file units.
    const double stepM = std::abs(other.info.pointScale) * other.take.source.unitScaleM;
    EXPECT_TRUE(d.sameShape) << name;
    EXPECT_TRUE(d.sameValidity) << name;
    EXPECT_LE(d.maxM, stepM) << name;
    EXPECT_GT(stepM, 0.0);
    std::cout << "  " << folder << "/" << name << " (" << other.info.processor << ", int16) vs "
              << floats.front() << ": max difference " << d.maxM << " m (" << d.maxM / stepM
              << " of a quantisation step of " << stepM << " m)\n";
  }
  // The events of the header read the same from every variant.
  for (const auto& name : ints) {
    const io::C3dFile other = io::readC3dFile(dir / name);
    ASSERT_FALSE(other.take.events.empty()) << name;
    EXPECT_EQ(other.take.events.front().label, reference.take.events.front().label) << name;
    EXPECT_EQ(other.take.events.front().fileFrame, reference.take.events.front().fileFrame) << name;
  }
}

TEST(C3dRealData, SixVariantsOfEachSampleReadAlike) {
  STEPGRAPH_REQUIRE_C3D();
  checkVariants("c3d.org/sample01", {"Eb015pr.c3d", "Eb015vr.c3d", "Eb015sr.c3d"},
                {"Eb015pi.c3d", "Eb015vi.c3d", "Eb015si.c3d"});
  checkVariants("c3d.org/sample02", {"pc_real.c3d", "Dec_real.c3d", "sgi_real.c3d"},
                {"pc_int.c3d", "DEC_INT.C3D", "sgi_int.c3d"});
}

TEST(C3dRealData, FormatCasesOfTheSharedFiles) {
  STEPGRAPH_REQUIRE_C3D();
  const auto dir = test::c3dDir();
  // SGI sample02: one parameter offset with its bytes swapped, repaired (its labels follow).
  {
    const io::C3dFile c = io::readC3dFile(dir / "c3d.org/sample02/sgi_int.c3d");
    bool noted = false;
    for (const auto& n : c.take.source.notes)
      noted = noted || n.find("bytes swapped") != std::string::npos;
    EXPECT_TRUE(noted);
    EXPECT_EQ(c.take.point(0).label, "RFT1");
  }
  // CMU 16_07: 330 points, labels 256.. in POINT:LABELS2, subject prefix.
  {
    const MarkerTake t = io::readC3d(dir / "cmu/16/16_07.c3d");
    ASSERT_EQ(t.pointCount(), 330);
    EXPECT_EQ(t.point(255).label, "Justin_Nancy:LULN6");
    EXPECT_EQ(t.point(255).name, "LULN6");
    EXPECT_EQ(t.point(255).subject, "Justin_Nancy");
    EXPECT_FALSE(t.point(329).name.empty());
  }
  // CMU 07_01: prefix liu:, heel and toe markers found by name.
  {
    const MarkerTake t = io::readC3d(dir / "cmu/07/07_01.c3d");
    EXPECT_EQ(t.subjects, std::vector<std::string>{"liu"});
    for (const char* name : {"LHEE", "RHEE", "LTOE", "RTOE", "LFWT", "RFWT", "LBWT", "RBWT"})
      EXPECT_GE(t.findPoint(name), 0) << name;
  }
  // OMCS: Plug-in Gait model outputs are told apart from the markers.
  {
    const MarkerTake t = io::readC3d(dir / "omcs/exampleOverground.c3d");
    int angles = 0, markers = 0;
    for (const PointTrack& p : t.points()) {
      angles += p.kind == PointKind::Angle;
      markers += p.kind == PointKind::Marker;
    }
    EXPECT_EQ(angles, 12);
    EXPECT_EQ(markers, 52);
    const int knee = t.findPoint("LKneeAngles");
    ASSERT_GE(knee, 0);
    EXPECT_EQ(t.point(knee).kind, PointKind::Angle);
    EXPECT_EQ(t.point(knee).fileUnit, "deg");
    EXPECT_EQ(t.point(t.findPoint("LHEE")).kind, PointKind::Marker);
    // Foot Strike / Foot Off with their contexts, on frames of the take.
    ASSERT_EQ(t.events.size(), 5u);
    EXPECT_EQ(t.events[0].kind, GaitEventKind::FootStrike);
    EXPECT_EQ(t.events[0].side, EventSide::Right);
    EXPECT_EQ(t.events[0].fileFrame, 120);  // 1.1946 s at 100 Hz, time 0 = frame 1
    for (const TakeEvent& e : t.events) {
      EXPECT_GE(e.fileFrame, t.firstFileFrame());
      EXPECT_LT(e.fileFrame, t.firstFileFrame() + t.frameCount());
    }
  }
  // Qualisys: first frame 705, LHS/RHS/LTO/RTO without contexts: side and kind from the label.
  {
    const MarkerTake t = io::readC3d(dir / "ezc3d/Qualisys.c3d");
    EXPECT_EQ(t.firstFileFrame(), 705);
    ASSERT_EQ(t.events.size(), 7u);
    EXPECT_EQ(t.events[0].label, "LHS");
    EXPECT_EQ(t.events[0].side, EventSide::Left);
    EXPECT_EQ(t.events[0].kind, GaitEventKind::FootStrike);
    EXPECT_EQ(t.events[0].fileFrame, 719);
    EXPECT_EQ(t.events[1].kind, GaitEventKind::FootOff);
    EXPECT_GE(t.findPoint("L_FCC"), 0);
    EXPECT_TRUE(t.source.warnings.empty()) << t.source.warnings.front();
  }
  // Optotrak: declares 1149 frames, holds 29; per-point units.
  {
    const io::C3dFile c = io::readC3dFile(dir / "ezc3d/Optotrak.c3d");
    EXPECT_EQ(c.info.declaredFrames, 1149);
    EXPECT_EQ(c.take.frameCount(), 29);
    ASSERT_FALSE(c.take.source.warnings.empty());
    EXPECT_NE(c.take.source.warnings.front().find("declares 1149 frames"), std::string::npos);
  }
  // DEC, first frame 0, POINT:DATA_START 0 (the header's block is used).
  {
    const io::C3dFile c = io::readC3dFile(dir / "ezc3d/read_NOTworking2.c3d");
    EXPECT_EQ(c.take.firstFileFrame(), 0);
    EXPECT_EQ(c.info.dataStartBlock, 5);
  }
  // BTS: names with blanks.
  {
    const MarkerTake t = io::readC3d(dir / "ezc3d/BTS.c3d");
    EXPECT_GE(t.findPoint("r heel"), 0);
    EXPECT_GE(t.findPoint("sacrum"), 0);
  }
  // Vicon Nexus: every valid residual is 0 (a valid sample, not a missing one).
  {
    const MarkerTake t = io::readC3d(dir / "ezc3d/Vicon.c3d");
    EXPECT_EQ(t.subjects, (std::vector<std::string>{"boite", "Daphnee"}));
    int valid = 0;
    for (int f = 0; f < t.frameCount(); ++f) valid += t.valid(f, 0);
    EXPECT_GT(valid, 0);
    EXPECT_EQ(t.residual(0, 0), 0.0f);
  }
}

}  // namespace
}  // namespace stepgraph
