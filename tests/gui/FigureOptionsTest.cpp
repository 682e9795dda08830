// Issue 23: figures a journal takes without editing, through the one figure model
// (stepgraph/views/Figure.h): title, subtitle, take labels, legend placement, panel letters,
// fonts, velocity ranges, U+2212 minus signs, EPS and TIFF, the CSV beside a figure, the grid
// of several transitions, and the command line that renders the same figure as the model.
// Accessibility is checked on the rasterised figure: every overlay line must stand apart from
// what lies under it in greyscale and under deuteranopia and protanopia simulations.
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkImageFlip.h>
#include <vtkNew.h>
#include <vtkTIFFReader.h>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "CliRun.h"
#include "GuiScenes.h"
#include "GuiTestSupport.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/Figure.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {
namespace {

namespace fs = std::filesystem;

const std::string kMinus = "\xe2\x88\x92";
const std::string kEllipsis = "\xe2\x80\xa6";

using ShellRun = test::CliResult;

ShellRun shell(const std::string& command) {
  return test::runShell(command);
}

using test::readText;

/// The sample graph with a mirrored copy of every take, and two participants whose takes have
/// the same name (as accad-female1 and accad-male1 both have C05_WalkToRun).
TransitionGraph mirroredGraph() {
  TransitionGraph graph = test::sampleWalkRunGraph();
  std::vector<TakeAlignment> takes;
  for (size_t i = 0; i < graph.takes.size(); ++i) {
    TakeAlignment take = graph.takes[i];
    const bool female = i % 2 == 0;
    take.participant = female ? "accad-female1" : "accad-male1";
    take.take = {std::string("accad/") + (female ? "Female1" : "Male1") + "/C0" +
                 std::to_string(i / 2) + "_WalkToRun.bvh"};
    takes.push_back(take);
    TakeAlignment mirror = take;
    mirror.take.mirrored = true;
    takes.push_back(mirror);
  }
  graph.takes = takes;
  return graph;
}

std::vector<const FigureBox*> texts(const FigureReport& r, const std::string& role) {
  std::vector<const FigureBox*> out;
  for (const FigureBox& b : r.texts)
    if (b.role == role) out.push_back(&b);
  return out;
}

FigureReport layOut(ChartView& view, double widthIn) {
  const double heightIn = view.preferredHeightIn(widthIn, 1.0);
  return view.layOut(widthIn * 72.0, heightIn * 72.0, 300.0 / 72.0);
}

TEST(FigureOptions, TitleSubtitleAndPanelLetterAreOffOrSet) {
  VelocityBandView view;
  view.setGraph(test::sampleWalkRunGraph());
  FigureReport r = layOut(view, 3.5);
  EXPECT_EQ(texts(r, "title").size(), 1u);
  EXPECT_FALSE(texts(r, "subtitle").empty());
  FigureLook look;
  look.showTitle = false;
  look.showSubtitle = false;
  look.panelLetter = "b";
  view.setLook(look);
  r = layOut(view, 3.5);
  EXPECT_TRUE(texts(r, "title").empty());
  EXPECT_TRUE(texts(r, "subtitle").empty());
  ASSERT_EQ(texts(r, "panel-letter").size(), 1u);
  EXPECT_EQ(texts(r, "panel-letter").front()->text, "b");
  look.showTitle = true;
  look.title = "Walking into a run";
  view.setLook(look);
  r = layOut(view, 3.5);
  ASSERT_EQ(texts(r, "title").size(), 1u);
  EXPECT_EQ(texts(r, "title").front()->text, "Walking into a run");

  StepBarsView bars;
  bars.setGraph(test::sampleWalkRunGraph());
  look.title.clear();
  look.showTitle = false;
  bars.setLook(look);
  r = layOut(bars, 3.5);
  EXPECT_TRUE(texts(r, "title").empty());
  EXPECT_TRUE(texts(r, "subtitle").empty());
  EXPECT_EQ(texts(r, "panel-letter").size(), 1u);
}

TEST(FigureOptions, EveryLegendPlacementLaysOutCleanlyAndTheLegendStaysSmall) {
  for (const LegendPlacement placement :
       {LegendPlacement::Auto, LegendPlacement::Above, LegendPlacement::Below,
        LegendPlacement::Right, LegendPlacement::Inside, LegendPlacement::Off}) {
    for (const double widthIn : {2.0, 3.5, 7.0}) {
      VelocityBandView view;
      const TransitionGraph g = test::sampleWalkRunGraph();
      view.setGraph(g);
      view.setOverlay(test::sampleOverlay(g));
      FigureLook look;
      look.legend = placement;
      view.setLook(look);
      const FigureReport r = layOut(view, widthIn);
      const std::string name =
          std::string(legendPlacementName(placement)) + " at " + std::to_string(widthIn) + " in";
      const auto legend = texts(r, "legend");
      EXPECT_EQ(legend.empty(), placement == LegendPlacement::Off) << name;
      // No two texts overlap, none leaves the page (Inside sits on the plot: its texts may
      // cover data, not other texts).
      for (size_t i = 0; i < r.texts.size(); ++i) {
        EXPECT_TRUE(r.texts[i].inside(r.widthPt, r.heightPt)) << name << ": " << r.texts[i].text;
        for (size_t j = i + 1; j < r.texts.size(); ++j) {
          EXPECT_FALSE(r.texts[i].overlaps(r.texts[j], 0.05))
              << name << ": '" << r.texts[i].text << "' and '" << r.texts[j].text << "'";
        }
      }
      // Issue 23: at column width the legend took about half the height. Now the plot keeps
      // a height of its own: the legend's extent is at most a third of the figure's.
      if (!legend.empty() && (placement == LegendPlacement::Below ||
                              placement == LegendPlacement::Above || widthIn < 5.0)) {
        double top = 1e9, bottom = -1e9;
        for (const FigureBox* b : legend) {
          top = std::min(top, b->yPt);
          bottom = std::max(bottom, b->yPt + b->heightPt);
        }
        if (placement != LegendPlacement::Right && placement != LegendPlacement::Inside) {
          EXPECT_LT(bottom - top, r.heightPt / 3.0) << name;
        }
      }
      for (const FigureBox& e : r.elements) {
        if (e.role == "plot") {
          EXPECT_GT(e.heightPt, 0.3 * r.heightPt) << name;
        }
      }
    }
  }
}

TEST(FigureOptions, NegativeTicksUseTheMinusSign) {
  VelocityBandView view;
  view.setGraph(test::sampleWalkRunGraph());
  const FigureReport r = layOut(view, 3.5);
  int negative = 0;
  for (const FigureBox* t : texts(r, "tick")) {
    EXPECT_NE(t->text.front(), '-') << "a hyphen for a minus: " << t->text;
    negative += t->text.rfind(kMinus, 0) == 0 ? 1 : 0;
  }
  EXPECT_GT(negative, 2);
}

TEST(FigureOptions, NarrowFiguresKeepWholeAxisTitles) {
  // Issue 23: at --width-in 2 the axis title was cut.
  VelocityBandView bands;
  bands.setGraph(test::sampleWalkRunGraph());
  StepBarsView bars;
  bars.setGraph(test::sampleWalkRunGraph());
  for (ChartView* view : {static_cast<ChartView*>(&bands), static_cast<ChartView*>(&bars)}) {
    const FigureReport r = layOut(*view, 2.0);
    const auto titles = texts(r, "axis-title");
    ASSERT_FALSE(titles.empty());
    for (const FigureBox* t : titles) {
      EXPECT_EQ(t->text.find(kEllipsis), std::string::npos) << "cut: " << t->text;
    }
  }
}

TEST(FigureOptions, RowLabelsAreUniqueAndMirrorsNamedAtColumnWidth) {
  StepBarsView bars;
  bars.setGraph(mirroredGraph());
  StepBarsOptions o;
  o.mirrors = MirrorMode::Show;
  bars.setOptions(o);
  const FigureReport r = layOut(bars, 3.5);
  std::vector<std::string> labels;
  for (const FigureBox* t : texts(r, "tick")) {
    if (t->xPt + t->widthPt < r.widthPt * 0.45 &&
        t->text.find_first_not_of("0123456789\xe2\x88\x92") != std::string::npos)
      labels.push_back(t->text);
  }
  ASSERT_EQ(labels.size(), bars.rows().size());
  int mirrors = 0;
  std::set<std::string> captures;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].find("(mirror)") != std::string::npos) {
      ++mirrors;
      continue;
    }
    EXPECT_TRUE(captures.insert(labels[i]).second) << "two rows read " << labels[i];
  }
  EXPECT_EQ(mirrors, static_cast<int>(labels.size() / 2));
  // The label map renames; a mirror without a line of its own says "(mirror)".
  FigureLook look;
  look.takeLabels = {{"C00_WalkToRun", "participant F, take 1"}};
  bars.setLook(look);
  bool renamed = false, mirrorRenamed = false;
  for (const auto& row : bars.rows()) {
    renamed |= row.label == "participant F, take 1";
    mirrorRenamed |= row.label == "participant F, take 1 (mirror)";
  }
  EXPECT_TRUE(renamed);
  EXPECT_TRUE(mirrorRenamed);
}

TEST(FigureOptions, LabelFilesAreCheckedLineByLine) {
  const auto labels =
      parseTakeLabels("# take\tlabel\n16_35\tS1\n\ncmu/16/16_36.amc\tS2\n", "l.tsv");
  EXPECT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels.at("16_35"), "S1");
  try {
    parseTakeLabels("16_35\tS1\n16_36 S2\n", "l.tsv");
    FAIL() << "a line without a tab was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("l.tsv:2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseTakeLabels("a\tb\na\tc\n", "l.tsv"), std::runtime_error);
}

TEST(FigureOptions, StdFillOnlyWhereItIsNarrowerThanTheRange) {
  // Two captures: mean +-1 std clipped to min/max is the whole band; no second fill.
  TransitionGraph two = test::sampleWalkRunGraph();
  for (GraphPoint& p : two.points) {
    p.minMps = p.meanMps - 0.2;
    p.maxMps = p.meanMps + 0.2;
    p.stdMps = 0.28;
  }
  VelocityBandView view;
  view.setGraph(two);
  EXPECT_FALSE(view.stdBandDrawn());
  for (const std::string& l : view.legendLabels()) EXPECT_EQ(l.find("std"), std::string::npos);
  view.setGraph(test::sampleWalkRunGraph());
  EXPECT_TRUE(view.stdBandDrawn()) << "eight captures: the std band is narrower than min/max";
}

/// Relative luminance of an sRGB pixel as seen: plain (greyscale print), or after a colour
/// vision simulation (Machado, Oliveira and Fernandes 2009, severity 1, on linear RGB).
double seenLuminance(const unsigned char* p, const std::array<double, 9>* m) {
  const auto lin = [](double v) {
    v /= 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  double r = lin(p[0]), g = lin(p[1]), b = lin(p[2]);
  if (m != nullptr) {
    const double rr = (*m)[0] * r + (*m)[1] * g + (*m)[2] * b;
    const double gg = (*m)[3] * r + (*m)[4] * g + (*m)[5] * b;
    const double bb = (*m)[6] * r + (*m)[7] * g + (*m)[8] * b;
    r = std::clamp(rr, 0.0, 1.0), g = std::clamp(gg, 0.0, 1.0), b = std::clamp(bb, 0.0, 1.0);
  }
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

constexpr std::array<double, 9> kDeuteranopia = {0.367322, 0.860646,  -0.227968, 0.280085, 0.672501,
                                                 0.047413, -0.011820, 0.042940,  0.968881};
constexpr std::array<double, 9> kProtanopia = {0.152286, 1.052583,  -0.204868, 0.114503, 0.786281,
                                               0.099216, -0.003882, -0.048116, 1.051998};

/// What a layer changes in the rasterised figure: the pixels that differ with and without it,
/// and how far their seen luminance moves (the 75th percentile: the line's core, not its
/// anti-aliased edges).
struct LayerContrast {
  size_t pixels = 0;
  double luminanceStep = 0.0;
};

LayerContrast contrast(vtkImageData* with, vtkImageData* without, const std::array<double, 9>* m,
                       const std::optional<Rgb>& under = std::nullopt) {
  int dims[3];
  with->GetDimensions(dims);
  std::vector<double> steps;
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const auto* a = static_cast<const unsigned char*>(with->GetScalarPointer(x, y, 0));
      const auto* b = static_cast<const unsigned char*>(without->GetScalarPointer(x, y, 0));
      if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) continue;
      // Only where the layer is drawn over a given fill (a band), when one is asked for.
      if (under && (std::abs(b[0] - under->r * 255) > 1.5 ||
                    std::abs(b[1] - under->g * 255) > 1.5 || std::abs(b[2] - under->b * 255) > 1.5))
        continue;
      steps.push_back(std::abs(seenLuminance(a, m) - seenLuminance(b, m)));
    }
  }
  LayerContrast c;
  c.pixels = steps.size();
  if (steps.empty()) return c;
  std::sort(steps.begin(), steps.end());
  c.luminanceStep = steps[steps.size() * 3 / 4];
  return c;
}

TEST(FigureAccessibility, OverlayLinesStandApartInGreyscaleAndForColourBlindReaders) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const TransitionGraph g = test::sampleWalkRunGraph();
  const SynthesisOverlay overlay = test::sampleOverlay(g);
  const ExportOptions size = presetOptions(*findFigurePreset("column"));
  const auto render = [&](const VelocityBandOptions& o, const SynthesisOverlay& ov) {
    VelocityBandView view;
    view.setGraph(g);
    FigureLook look;
    look.legend = LegendPlacement::Off;  // the plot's pixels only
    view.setLook(look);
    view.setOptions(o);
    view.setOverlay(ov);
    return renderImage(view, size);
  };
  const VelocityBandOptions all;
  const auto full = render(all, overlay);
  struct Case {
    const char* name;
    bool VelocityBandOptions::*flag;
  };
  for (const Case c : {Case{"synthesised", &VelocityBandOptions::showSynthesis},
                       Case{"linear baseline", &VelocityBandOptions::showLinear},
                       Case{"mean", &VelocityBandOptions::showMean},
                       Case{"requested", &VelocityBandOptions::showRequested}}) {
    VelocityBandOptions o = all;
    o.*c.flag = false;
    const auto without = render(o, overlay);
    for (const auto& [vision, m] :
         {std::pair<const char*, const std::array<double, 9>*>{"greyscale", nullptr},
          {"deuteranopia", &kDeuteranopia},
          {"protanopia", &kProtanopia}}) {
      const LayerContrast k = contrast(full, without, m);
      EXPECT_GT(k.pixels, 300u) << c.name << " is hardly drawn";
      // Relative luminance: the bands are light (> 0.5), every line over them dark (< 0.2),
      // so a line moves what lies under it by well over 0.25 however it is seen; and so
      // where it crosses each band (issue 23: the green and pink lines had the std band's
      // lightness and vanished on it).
      EXPECT_GT(k.luminanceStep, 0.25) << c.name << " fades into what lies under it in " << vision;
      const Theme theme = Theme::standard();
      for (const auto& [band, fill] :
           {std::pair<const char*, Rgb>{"std band", theme.stdBand}, {"min/max band", theme.band}}) {
        const LayerContrast over = contrast(full, without, m, fill);
        if (over.pixels < 40) continue;  // this line does not cross that band
        EXPECT_GT(over.luminanceStep, 0.25)
            << c.name << " fades into the " << band << " in " << vision;
      }
    }
  }
  // With no error at all (achieved = requested) both stay visible: the synthesised line on
  // top, the requested profile's hollow squares around its diamonds.
  SynthesisOverlay exact = overlay;
  exact.achieved = overlay.requested;
  exact.achieved.label = overlay.achieved.label;
  const auto exactFull = render(all, exact);
  for (bool VelocityBandOptions::*flag :
       {&VelocityBandOptions::showSynthesis, &VelocityBandOptions::showRequested}) {
    VelocityBandOptions o = all;
    o.*flag = false;
    const LayerContrast k = contrast(exactFull, render(o, exact), nullptr);
    EXPECT_GT(k.pixels, 300u) << (flag == &VelocityBandOptions::showSynthesis ? "synthesised"
                                                                              : "requested")
                              << " hidden by the other";
  }
}

class FigureModel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir();
    graph_ = test::sampleWalkRunGraph();
    io::writeLookupTable(test::sampleTable({graph_}), dir_ / "lookup.json");
    std::ofstream(dir_ / "walk_run.json") << test::sampleSynthesisReportJson(graph_);
  }
  ShellRun render(const std::string& args) const {
    return shell(std::string("'") + STEPGRAPH_CLI_PATH + "' render " + args);
  }
  std::string table() const { return "--table '" + dir_.string() + "'"; }
  fs::path dir_;
  TransitionGraph graph_;
};

TEST_F(FigureModel, TheCommandLineRendersWhatTheModelRenders) {
  STEPGRAPH_REQUIRE_DISPLAY();
  FigureOptions o;
  o.kind = FigureKind::Bands;
  o.from = "walk";
  o.to = "run";
  o.preset = "custom";
  o.unit = LengthUnit::Millimetres;
  o.width = 85.0;
  o.dpi = 200.0;
  o.look.showTitle = false;
  o.look.subtitle = "n = 8, it's a test";
  o.look.legend = LegendPlacement::Below;
  o.look.panelLetter = "(c)";
  o.font = "liberation-sans";
  o.range = RangeMode::Nice;
  o.csv = true;
  o.format = ExportFormat::Png;
  const fs::path direct = dir_ / "direct.png";
  renderFigure(o, {graph_}, test::sampleOverlay(graph_), direct);
  const std::string overlay = (dir_ / "walk_run.json").string();
  std::string command = figureCommandText(o, {dir_.string(), overlay}, dir_ / "cli.png");
  EXPECT_NE(command.find("--width-mm 85"), std::string::npos) << command;
  EXPECT_NE(command.find("'n = 8, it'\\''s a test'"), std::string::npos) << command;
  ASSERT_EQ(command.rfind("stepgraph render bands ", 0), 0u) << command;
  command.replace(0, std::string("stepgraph").size(), std::string("'") + STEPGRAPH_CLI_PATH + "'");
  const ShellRun r = shell(command);
  ASSERT_EQ(r.exitCode, 0) << command << "\n" << r.out;
  const auto a = test::readPng(direct), b = test::readPng(dir_ / "cli.png");
  const test::ImageComparison diff = test::compareImages(b, a);
  EXPECT_TRUE(diff.sameSize);
  EXPECT_EQ(diff.error, 0.0) << "the command line drew another figure";
  int dims[3];
  a->GetDimensions(dims);
  EXPECT_EQ(dims[0], static_cast<int>(std::lround(85.0 / 25.4 * 200.0)));
  EXPECT_EQ(readText(dir_ / "direct.csv"), readText(dir_ / "cli.csv"));
}

TEST_F(FigureModel, JournalFlagsReachThePdfAndTheCsv) {
  STEPGRAPH_REQUIRE_DISPLAY();
  std::ofstream(dir_ / "labels.tsv") << "# renamed for the paper\n"
                                     << graph_.takes.front().take.id << "\tParticipant A\n";
  ShellRun r =
      render("bands " + table() +
             " --from walk --to run --no-title --font liberation-serif "
             "--labels '" +
             (dir_ / "labels.tsv").string() + "' --highlight '" + graph_.takes.front().take.name() +
             "' --legend below --csv --figure column "
             "--out '" +
             (dir_ / "f.pdf").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const ShellRun fonts = shell("pdffonts '" + (dir_ / "f.pdf").string() + "'");
  EXPECT_NE(fonts.out.find("LiberationSerif"), std::string::npos) << fonts.out;
  EXPECT_EQ(fonts.out.find("DejaVu"), std::string::npos) << fonts.out;
  const ShellRun text = shell("pdftotext '" + (dir_ / "f.pdf").string() + "' -");
  EXPECT_NE(text.out.find("Participant A"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("root velocity per aligned step"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(kMinus), std::string::npos) << "no minus sign in " << text.out;
  // The CSV: every value drawn, the mean equal to the graph's.
  const std::string csv = readText(dir_ / "f.csv");
  ASSERT_EQ(csv.rfind("layer,label,aligned_step,value_mps\n", 0), 0u) << csv;
  size_t means = 0;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("mean,", 0) != 0) continue;
    const auto last = line.find_last_of(',');
    const auto prev = line.find_last_of(',', last - 1);
    const int step = std::stoi(line.substr(prev + 1, last - prev - 1));
    const double v = std::stod(line.substr(last + 1));
    for (const GraphPoint& p : graph_.points)
      if (p.alignedStep == step) {
        EXPECT_NEAR(v, p.meanMps, 1e-5);
      }
    ++means;
  }
  EXPECT_EQ(means, graph_.points.size());
  // EPS and TIFF, as journals ask for them.
  r = render("bars " + table() + " --from walk --to run --figure column --out '" +
             (dir_ / "f.eps").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(readText(dir_ / "f.eps").rfind("%!PS-Adobe-3.0 EPSF-3.0", 0), 0u);
  r = render("bars " + table() + " --from walk --to run --figure column --dpi 150 --out '" +
             (dir_ / "f.tif").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  r = render("bars " + table() + " --from walk --to run --figure column --dpi 150 --out '" +
             (dir_ / "f.png").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  vtkNew<vtkTIFFReader> tiff;
  tiff->SetFileName((dir_ / "f.tif").c_str());
  tiff->Update();
  // The TIFF's rows run from the top (its default orientation); vtkTIFFReader keeps them so,
  // VTK images start at the bottom: turned over, the TIFF is the PNG's pixels exactly.
  vtkNew<vtkImageFlip> flip;
  flip->SetInputConnection(tiff->GetOutputPort());
  flip->SetFilteredAxis(1);
  flip->Update();
  const test::ImageComparison same =
      test::compareImages(flip->GetOutput(), test::readPng(dir_ / "f.png"));
  EXPECT_TRUE(same.sameSize) << same.candidateWidth << "x" << same.candidateHeight;
  EXPECT_EQ(same.error, 0.0);
  // Usage errors name the option and what it takes.
  r = render("bands " + table() + " --from walk --to run --legend top --out '" +
             (dir_ / "x.png").string() + "'");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("inside"), std::string::npos) << r.out;
  r = render("bands " + table() + " --from walk --to run --font Arial --out '" +
             (dir_ / "x.png").string() + "'");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("liberation-sans"), std::string::npos) << r.out;
  r = render("bands " + table() + " --from walk --to run --y-range 3:1 --out '" +
             (dir_ / "x.png").string() + "'");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  std::ofstream(dir_ / "bad.tsv") << "16_35 no tab here\n";
  r = render("bands " + table() + " --from walk --to run --labels '" + (dir_ / "bad.tsv").string() +
             "' --out '" + (dir_ / "x.png").string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("bad.tsv:1:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(FigureModel, GridPanelsShareTheirAxes) {
  STEPGRAPH_REQUIRE_DISPLAY();
  TransitionGraph slow = graph_;
  slow.origin = "stand";
  slow.target = "walk";
  for (GraphPoint& p : slow.points) p.meanMps *= 0.4, p.minMps *= 0.4, p.maxMps *= 0.4;
  for (TakeAlignment& t : slow.takes)
    for (AlignedStep& s : t.steps) s.speedMps *= 0.4;
  io::writeLookupTable(test::sampleTable({graph_, slow}), dir_ / "lookup.json");
  const ShellRun r = render("grid " + table() +
                            " --transitions 'walk>run,stand:walk' --figure page "
                            "--y-range auto --csv --out '" +
                            (dir_ / "grid.svg").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string svg = readText(dir_ / "grid.svg");
  EXPECT_NE(svg.find(">a</text>"), std::string::npos);
  EXPECT_NE(svg.find(">b</text>"), std::string::npos);
  EXPECT_NE(svg.find(">walk &gt; run</text>"), std::string::npos);
  EXPECT_NE(svg.find(">stand &gt; walk</text>"), std::string::npos);
  const std::string csv = readText(dir_ / "grid.csv");
  EXPECT_NE(csv.find("\nwalk>run,mean,"), std::string::npos);
  EXPECT_NE(csv.find("\nstand>walk,mean,"), std::string::npos);
  // Shared axes: both panels have the same velocity ticks (the slow one's axis reaches the fast
  // one's top).
  size_t fives = 0;
  for (size_t at = svg.find(">5</text>"); at != std::string::npos;
       at = svg.find(">5</text>", at + 1))
    ++fives;
  EXPECT_EQ(fives, 2u) << "the slow panel's axis stops short of the fast one's 5 m/s";
  EXPECT_EQ(svg.find(">2.0</text>"), std::string::npos) << "a panel has an axis of its own";
  const ShellRun bad = render("grid " + table() + " --transitions 'walk>run,nowhere' --out '" +
                              (dir_ / "bad.png").string() + "'");
  EXPECT_EQ(bad.exitCode, 2) << bad.out;
  EXPECT_NE(bad.out.find("ORIGIN>TARGET"), std::string::npos) << bad.out;
  const ShellRun missing = render("grid " + table() + " --transitions 'walk>run,run>jump' --out '" +
                                  (dir_ / "bad.png").string() + "'");
  EXPECT_EQ(missing.exitCode, 1) << missing.out;
  EXPECT_NE(missing.out.find("run > jump"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace stepgraph::views
