// Figures for print: the layout engine's boxes at every preset, width and scale (nothing
// overlaps, nothing leaves the page, no text under 7 pt), PNG = PDF = SVG once rasterised
// (pdftoppm, rsvg-convert, SSIM), fonts embedded in the PDF (pdffonts), the key step telling
// from its neighbours under deuteranopia and protanopia, mirrors merged, legends of what is
// drawn, and the CLI refusing wrong figures.
#include <gtest/gtest.h>

#include <vtkImageData.h>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include "CliRun.h"
#include "GuiScenes.h"
#include "GuiTestSupport.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "stepgraph/io/LookupTableJson.h"
#include "stepgraph/io/MotionIO.h"
#include "stepgraph/pipeline/TakeContacts.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SkeletonView.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace stepgraph::views {
namespace {

namespace fs = std::filesystem;

using CliRun = test::CliResult;

CliRun run(const std::string& command) {
  return test::runShell(command);
}

bool haveTool(const char* tool) {
  return run(std::string("command -v ") + tool + " > /dev/null").exitCode == 0;
}

/// The sample walk > run graph with a mirrored copy of every take (as `analyze` makes them)
/// and long, path-like take names.
TransitionGraph mirroredGraph() {
  TransitionGraph graph = test::sampleWalkRunGraph();
  std::vector<TakeAlignment> takes;
  for (TakeAlignment take : graph.takes) {
    take.take = {"cmu_asfamc/127/" + take.take.id + ".amc"};
    takes.push_back(take);
    TakeAlignment mirror = take;
    mirror.take.mirrored = true;
    takes.push_back(mirror);
  }
  graph.takes = takes;
  return graph;
}

TransitionGraph derivedGraph() {
  TransitionGraph derived = test::sampleWalkRunGraph();
  std::swap(derived.origin, derived.target);
  derived.takes.clear();
  derived.derived = true;
  derived.derivedFrom = "walk>run";
  return derived;
}

/// Every kind of chart figure, as a fresh view.
struct Kind {
  std::string name;
  std::function<std::unique_ptr<ChartView>()> make;
};

std::vector<Kind> kinds() {
  return {
      {"bars-both",
       [] {
         auto v = std::make_unique<StepBarsView>();
         v->setGraph(mirroredGraph());
         v->setHighlightedTake(2);
         return std::unique_ptr<ChartView>(std::move(v));
       }},
      {"bars-after",
       [] {
         auto v = std::make_unique<StepBarsView>();
         v->setGraph(mirroredGraph());
         StepBarsOptions o;
         o.panels = StepPanels::After;
         o.mirrors = MirrorMode::Show;
         v->setOptions(o);
         return std::unique_ptr<ChartView>(std::move(v));
       }},
      {"bars-before",
       [] {
         auto v = std::make_unique<StepBarsView>();
         v->setGraph(test::sampleWalkRunGraph());
         StepBarsOptions o;
         o.panels = StepPanels::Before;
         v->setOptions(o);
         return std::unique_ptr<ChartView>(std::move(v));
       }},
      {"bands",
       [] {
         auto v = std::make_unique<VelocityBandView>();
         v->setGraph(mirroredGraph());
         return std::unique_ptr<ChartView>(std::move(v));
       }},
      {"bands-overlay",
       [] {
         auto v = std::make_unique<VelocityBandView>();
         const TransitionGraph g = test::sampleWalkRunGraph();
         v->setGraph(g);
         v->setOverlay(test::sampleOverlay(g));
         v->setHighlightedTake(1);
         return std::unique_ptr<ChartView>(std::move(v));
       }},
      {"bands-derived",
       [] {
         auto v = std::make_unique<VelocityBandView>();
         v->setGraph(derivedGraph());
         return std::unique_ptr<ChartView>(std::move(v));
       }},
  };
}

/// Layout failures of one report, one line each.
std::string layoutProblems(const FigureReport& r, double minTextPt) {
  std::ostringstream out;
  for (size_t i = 0; i < r.texts.size(); ++i) {
    const FigureBox& a = r.texts[i];
    if (!a.inside(r.widthPt, r.heightPt))
      out << "off the canvas: " << a.role << " '" << a.text << "' at " << a.xPt << "," << a.yPt
          << " " << a.widthPt << "x" << a.heightPt << "\n";
    if (a.sizePt < minTextPt - 1e-9)
      out << "below " << minTextPt << " pt: " << a.role << " '" << a.text << "' " << a.sizePt
          << " pt\n";
    for (size_t j = i + 1; j < r.texts.size(); ++j) {
      if (a.overlaps(r.texts[j], 0.05))
        out << "overlap: " << a.role << " '" << a.text << "' and " << r.texts[j].role << " '"
            << r.texts[j].text << "'\n";
    }
    for (const FigureBox& e : r.elements) {
      if ((e.role == "plot" || e.role == "colour-bar" || e.role == "legend-symbol") &&
          a.overlaps(e, 0.3))
        out << "text on a " << e.role << ": " << a.role << " '" << a.text << "'\n";
    }
  }
  return out.str();
}

TEST(FigureLayout, NoTextOverlapsOrLeavesThePageAtAnyPresetWidthOrScale) {
  // The presets, and widths from 3 to 14 in between them; each at scale 1, 2 and 3 (the
  // layout is in points at the final size, so the density must change nothing).
  struct Width {
    double widthIn, fontScale;
  };
  std::vector<Width> widths;
  for (const FigurePreset& p : figurePresets()) widths.push_back({p.widthIn, p.fontScale});
  for (double w : {3.0, 4.5, 5.5, 10.0, 14.0}) widths.push_back({w, 1.0});
  widths.push_back({14.0, 1.75});
  int checked = 0;
  for (const Kind& kind : kinds()) {
    for (const Width& w : widths) {
      for (double scale : {1.0, 2.0, 3.0}) {
        auto view = kind.make();
        Theme t = view->theme();
        t.scale = w.fontScale;
        view->setTheme(t);
        view->update();
        const double heightIn = view->preferredHeightIn(w.widthIn, 1.0);
        (void)view->layOut(w.widthIn * 72, heightIn * 72, 300.0 * scale / 72.0);
        const FigureReport& report = view->lastReport();
        EXPECT_GT(report.texts.size(), 5u);
        EXPECT_EQ(layoutProblems(report, 7.0), "")
            << kind.name << " at " << w.widthIn << " in (type x" << w.fontScale << "), scale "
            << scale;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 9 * 3);
}

// Names are not always UTF-8 (a Latin-1 file name) and a long one is shortened, maybe in the
// middle of a character. Either once put cairo's measuring context into an error state in which
// every later text measured 0 pt wide, so this chart and every chart after it stacked its text.
TEST(FigureLayout, NamesThatAreNotUtf8DoNotBreakTheLayout) {
  TransitionGraph graph = test::sampleWalkRunGraph();
  ASSERT_GE(graph.takes.size(), 2u);
  graph.takes[0].take.id = "latin1/caf\xe9_walk_run.bvh";  // é in Latin-1: not UTF-8
  graph.takes[0].participant = "r\xe9mi";
  graph.takes[1].take.id =
      "utf8/\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9"
      "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9_walk.bvh";
  StepBarsView bars;
  bars.setGraph(graph);
  const FigureReport& report = bars.layOut(7.0 * 72, 5.0 * 72, 300.0 / 72.0);  // every row named
  EXPECT_EQ(layoutProblems(report, 7.0), "");
  bool replacementShown = false;
  for (const FigureBox& t : report.texts) {
    EXPECT_GT(t.widthPt, 0.0) << t.role << " '" << t.text << "'";
    replacementShown |= t.text.find("\xef\xbf\xbd") != std::string::npos;  // U+FFFD
  }
  EXPECT_TRUE(replacementShown);
  // And the next figure, measured after those names, still lays out.
  VelocityBandView band;
  band.setGraph(test::sampleWalkRunGraph());
  const FigureReport& next = band.layOut(3.5 * 72, 2.6 * 72, 300.0 / 72.0);
  EXPECT_EQ(layoutProblems(next, 7.0), "");
  for (const FigureBox& t : next.texts) EXPECT_GT(t.widthPt, 0.0) << t.text;
}

TEST(FigureLayout, AlignedStepsAsFarApartAsTheFramesLimitGiveAFewTicks) {
  // A hostile table may hold aligned steps up to the frames limit (1,000,000) either side of
  // the key step: a tick at every step asked for gigabytes (and overflowed int at INT_MAX).
  TransitionGraph graph = test::sampleWalkRunGraph();
  GraphPoint far = graph.points.front();
  far.alignedStep = -1'000'000;
  graph.points.insert(graph.points.begin(), far);
  far.alignedStep = 1'000'000;
  graph.points.push_back(far);
  VelocityBandView view;
  view.setGraph(graph);
  view.update();
  (void)view.layOut(7.0 * 72, 4.0 * 72, 300.0 / 72.0);
  std::vector<long long> steps;
  for (const FigureBox& box : view.lastReport().texts) {
    if (box.role != "tick") continue;
    char* end = nullptr;
    const long long value = std::strtoll(box.text.c_str(), &end, 10);
    if (end != box.text.c_str() && *end == '\0' && std::abs(value) >= 10) steps.push_back(value);
  }
  ASSERT_FALSE(steps.empty()) << "the bottom axis has ticks beyond the speed scale's";
  EXPECT_LE(steps.size(), 40u);
  // 1-2-5 strides anchored on 0: every tick is a multiple of the stride between them.
  const long long stride = steps.size() > 1 ? std::llabs(steps[1] - steps[0]) : 1;
  for (long long v : steps) EXPECT_EQ(v % stride, 0) << v << " with stride " << stride;
  EXPECT_EQ(layoutProblems(view.lastReport(), 7.0), "");
}

TEST(FigureLayout, ThePngExportAtEveryScaleHasTheComposedLayout) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const fs::path dir = test::tempDir();
  for (const Kind& kind : kinds()) {
    for (const FigurePreset& preset : figurePresets()) {
      for (double scale : {1.0, 2.0, 3.0}) {
        if (preset.name == "page" && scale > 2.0) continue;  // 6300 px: slow, adds nothing
        if (preset.name == "slide" && scale > 1.0) continue;
        auto view = kind.make();
        ExportOptions options = presetOptions(preset);
        options.scale = scale;
        const fs::path out = dir / (kind.name + "_" + preset.name + ".png");
        exportFigure(*view, out, options);
        const auto image = test::readPng(out);
        int dims[3];
        image->GetDimensions(dims);
        EXPECT_EQ(dims[0], static_cast<int>(std::lround(preset.widthIn * preset.dpi * scale)));
        EXPECT_EQ(layoutProblems(view->lastReport(), 7.0), "")
            << kind.name << " " << preset.name << " scale " << scale;
        EXPECT_NEAR(view->lastReport().widthPt, preset.widthIn * 72, 1e-6);
      }
    }
  }
}

/// Luminance in [0, 1] of an RGB(A) image, rows from the bottom (VTK's order).
std::vector<double> luminance(vtkImageData* image, int& w, int& h) {
  int dims[3];
  image->GetDimensions(dims);
  w = dims[0];
  h = dims[1];
  const int comps = image->GetNumberOfScalarComponents();
  std::vector<double> out(static_cast<size_t>(w) * h);
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < out.size(); ++i) {
    const unsigned char* q = p + i * comps;
    double r = q[0], g = q[1], b = q[2];
    if (comps == 4) {  // composite on white (rsvg leaves the page transparent)
      const double a = q[3] / 255.0;
      r = r * a + 255 * (1 - a), g = g * a + 255 * (1 - a), b = b * a + 255 * (1 - a);
    }
    out[i] = (0.299 * r + 0.587 * g + 0.114 * b) / 255.0;
  }
  return out;
}

/// Mean SSIM over 8x8 windows (stride 4) of two images of the same size (rasterisers round a
/// fractional page size up or down: a pixel of difference is compared over the common part).
double ssim(vtkImageData* a, vtkImageData* b) {
  int wa = 0, ha = 0, wb = 0, hb = 0;
  const auto la = luminance(a, wa, ha), lb = luminance(b, wb, hb);
  if (std::abs(wa - wb) > 1 || std::abs(ha - hb) > 1) return -1.0;
  // Rows are stored from the bottom: align the tops (the page's origin).
  const int w = std::min(wa, wb), h = std::min(ha, hb);
  const auto at = [](const std::vector<double>& l, int width, int height, int x, int yFromTop) {
    return l[static_cast<size_t>(height - 1 - yFromTop) * width + x];
  };
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0.0;
  int windows = 0;
  for (int y = 0; y + 8 <= h; y += 4) {
    for (int x = 0; x + 8 <= w; x += 4) {
      double ma = 0, mb = 0;
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          ma += at(la, wa, ha, x + i, y + j), mb += at(lb, wb, hb, x + i, y + j);
        }
      ma /= 64, mb /= 64;
      double va = 0, vb = 0, cov = 0;
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          const double pa = at(la, wa, ha, x + i, y + j) - ma;
          const double pb = at(lb, wb, hb, x + i, y + j) - mb;
          va += pa * pa, vb += pb * pb, cov += pa * pb;
        }
      va /= 63, vb /= 63, cov /= 63;
      sum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  return windows > 0 ? sum / windows : -1.0;
}

TEST(FigureFidelity, PdfAndSvgRasteriseToThePngAtEveryPreset) {
  STEPGRAPH_REQUIRE_DISPLAY();
  for (const char* tool : {"pdftoppm", "pdffonts", "rsvg-convert"}) {
    ASSERT_TRUE(haveTool(tool)) << tool << " is missing: ./dev setup installs poppler-utils "
                                << "and librsvg2-bin";
  }
  const fs::path dir = test::tempDir();
  int compared = 0;
  for (const Kind& kind : kinds()) {
    if (kind.name == "bars-before" || kind.name == "bands-derived") continue;
    for (const FigurePreset& preset : figurePresets()) {
      // The vector files rasterised at the preset's density, the PNG's.
      const ExportOptions options = presetOptions(preset);
      const std::string stem = (dir / (kind.name + "_" + preset.name)).string();
      auto view = kind.make();
      exportFigure(*view, stem + ".png", options);
      ExportOptions vector = options;
      exportFigure(*view, stem + ".pdf", vector);
      exportFigure(*view, stem + ".svg", vector);
      const std::string dpi = std::to_string(static_cast<int>(options.dpi));
      ASSERT_EQ(
          run("pdftoppm -r " + dpi + " -png -singlefile '" + stem + ".pdf' '" + stem + "_pdf'")
              .exitCode,
          0);
      ASSERT_EQ(run("rsvg-convert -d " + dpi + " -p " + dpi + " '" + stem + ".svg' -o '" + stem +
                    "_svg.png'")
                    .exitCode,
                0);
      const auto png = test::readPng(stem + ".png");
      for (const char* raster : {"_pdf.png", "_svg.png"}) {
        const auto other = test::readPng(stem + raster);
        const double s = ssim(png, other);
        EXPECT_GE(s, 0.90) << kind.name << " " << preset.name << raster << ": SSIM " << s;
        ++compared;
      }
      // Every font of the PDF is embedded: pdffonts' "emb" column says yes on every row.
      const CliRun fonts = run("pdffonts '" + stem + ".pdf'");
      ASSERT_EQ(fonts.exitCode, 0);
      std::istringstream lines(fonts.out);
      std::string line;
      int rows = 0;
      for (int n = 0; std::getline(lines, line); ++n) {
        if (n < 2 || line.empty()) continue;  // header lines
        ++rows;
        EXPECT_NE(line.find(" yes "), std::string::npos) << "not embedded: " << line;
      }
      EXPECT_GE(rows, 1) << fonts.out;
    }
  }
  EXPECT_EQ(compared, 4 * 3 * 2);
}

// The SVG colour bar was once drawn as separate rectangles whose anti-aliased edges left white
// hairline seams at 150 dpi (issue 23, item 9). The velocity scale is viridis, whose lightness
// rises monotonically: across the rasterised bar's middle row every pixel is opaque and no
// lighter than the next one, beyond rounding. A seam is a light spike.
TEST(FigureFidelity, SvgColourBarHasNoSeamsWhenRasterised) {
  STEPGRAPH_REQUIRE_DISPLAY();
  ASSERT_TRUE(haveTool("rsvg-convert")) << "./dev setup installs librsvg2-bin";
  const fs::path dir = test::tempDir();
  for (double dpi : {150.0, 300.0}) {
    auto view = kinds().front().make();  // step bars: the colour bar sits above them
    ExportOptions options;
    options.widthIn = 3.5;
    options.dpi = dpi;
    const std::string stem = (dir / ("bars_" + std::to_string(static_cast<int>(dpi)))).string();
    exportFigure(*view, stem + ".svg", options);
    const FigureBox* bar = nullptr;
    for (const FigureBox& e : view->lastReport().elements) {
      if (e.role == "colour-bar") bar = &e;
    }
    ASSERT_NE(bar, nullptr) << "no colour bar in the layout report";
    const std::string d = std::to_string(static_cast<int>(dpi));
    ASSERT_EQ(
        run("rsvg-convert -d " + d + " -p " + d + " '" + stem + ".svg' -o '" + stem + "_svg.png'")
            .exitCode,
        0);
    const auto image = test::readPng(stem + "_svg.png");
    int dims[3];
    image->GetDimensions(dims);
    const int components = image->GetNumberOfScalarComponents();
    const double pxPerPt = dpi / 72.0;
    const int row = static_cast<int>(std::lround((bar->yPt + bar->heightPt / 2.0) * pxPerPt));
    const int first = static_cast<int>(std::ceil(bar->xPt * pxPerPt)) + 1;
    const int last = static_cast<int>(std::floor((bar->xPt + bar->widthPt) * pxPerPt)) - 2;
    ASSERT_GT(last - first, 50) << "the bar is " << last - first << " px wide";
    ASSERT_LT(row, dims[1]);
    const int y = dims[1] - 1 - row;  // VTK's rows run bottom-up
    double previous = -1.0;
    int seams = 0;
    for (int x = first; x <= last; ++x) {
      const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      if (components == 4 && p[3] != 255) ++seams;  // see-through: a gap between rectangles
      const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      if (previous >= 0.0 && luma > previous + 12.0) {
        // Rising is the scale itself; a spike is lighter than both neighbours.
        const auto* next = static_cast<const unsigned char*>(image->GetScalarPointer(x + 1, y, 0));
        const double nextLuma = 0.2126 * next[0] + 0.7152 * next[1] + 0.0722 * next[2];
        if (nextLuma + 12.0 < luma) ++seams;
      }
      previous = luma;
    }
    EXPECT_EQ(seams, 0) << "at " << dpi << " dpi, across " << last - first + 1 << " px of " << stem
                        << "_svg.png";
  }
}

/// Machado, Oliveira and Fernandes (2009), severity 1, on linear RGB.
Rgb simulate(const Rgb& c, const std::array<double, 9>& m) {
  const auto lin = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = lin(c.r), g = lin(c.g), b = lin(c.b);
  return {std::clamp(m[0] * r + m[1] * g + m[2] * b, 0.0, 1.0),
          std::clamp(m[3] * r + m[4] * g + m[5] * b, 0.0, 1.0),
          std::clamp(m[6] * r + m[7] * g + m[8] * b, 0.0, 1.0)};
}
constexpr std::array<double, 9> kDeuteranopia = {0.367322, 0.860646,  -0.227968, 0.280085, 0.672501,
                                                 0.047413, -0.011820, 0.042940,  0.968881};
constexpr std::array<double, 9> kProtanopia = {0.152286, 1.052583,  -0.204868, 0.114503, 0.786281,
                                               0.099216, -0.003882, -0.048116, 1.051998};

/// Standard deviation of the simulated luminance inside a box (inset by a fifth): a hatch
/// makes texture no colour vision loses.
double texture(vtkImageData* image, const FigureBox& box, double pxPerPt,
               const std::array<double, 9>& m) {
  int dims[3];
  image->GetDimensions(dims);
  const double insetX = box.widthPt * 0.2, insetY = box.heightPt * 0.2;
  const int x0 = static_cast<int>((box.xPt + insetX) * pxPerPt);
  const int x1 = static_cast<int>((box.xPt + box.widthPt - insetX) * pxPerPt);
  const int y0 = static_cast<int>((box.yPt + insetY) * pxPerPt);
  const int y1 = static_cast<int>((box.yPt + box.heightPt - insetY) * pxPerPt);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const auto* p =
          static_cast<const unsigned char*>(image->GetScalarPointer(x, dims[1] - 1 - y, 0));
      const Rgb s = simulate({p[0] / 255.0, p[1] / 255.0, p[2] / 255.0}, m);
      const double l = 0.2126 * s.r + 0.7152 * s.g + 0.0722 * s.b;
      sum += l, sum2 += l * l, ++n;
    }
  }
  if (n == 0) return 0.0;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

TEST(FigureColourVision, KeyStepStaysDistinctUnderDeuteranopiaAndProtanopia) {
  STEPGRAPH_REQUIRE_DISPLAY();
  StepBarsView view;
  view.setGraph(test::sampleWalkRunGraph());
  ExportOptions options = presetOptions(*findFigurePreset("column"));
  const auto image = renderImage(view, options);
  const double pxPerPt = options.dpi / 72.0;
  int keys = 0;
  for (const FigureBox& key : view.lastReport().elements) {
    if (key.role != "key-step") continue;
    // Its neighbours: the plain kept steps of the same row in the same panel.
    for (const FigureBox& other : view.lastReport().elements) {
      if (other.role != "step" || std::abs(other.yPt - key.yPt) > 0.01 ||
          std::abs(other.xPt - key.xPt) > 2.5 * key.widthPt)
        continue;
      for (const auto* m : {&kDeuteranopia, &kProtanopia}) {
        const double k = texture(image, key, pxPerPt, *m);
        const double n = texture(image, other, pxPerPt, *m);
        EXPECT_GT(k, 0.08) << "key step of " << key.text << " has no visible pattern";
        EXPECT_LT(n, 0.03) << "a plain step of " << other.text << " is not plain";
        EXPECT_GT(k - n, 0.06);
      }
      ++keys;
    }
  }
  EXPECT_GT(keys, 8);
}

TEST(FigureMirrors, MergeShowsOneRowPerCaptureShowEveryClipHideTheCaptured) {
  const TransitionGraph graph = mirroredGraph();
  const size_t captures = graph.takes.size() / 2;
  StepBarsView bars;
  bars.setGraph(graph);
  EXPECT_EQ(bars.options().mirrors, MirrorMode::Merge) << "merge is the default";
  ASSERT_EQ(bars.rows().size(), captures);
  for (const auto& row : bars.rows()) {
    EXPECT_EQ(row.members.size(), 2u);
    EXPECT_FALSE(graph.takes[static_cast<size_t>(row.take)].take.mirrored)
        << "a row draws the capture";
    EXPECT_EQ(row.label.find('/'), std::string::npos) << "labels are file names";
  }
  // Both clips of a capture map to its row; picking returns the drawn take.
  EXPECT_EQ(bars.rowOfTake(0), bars.rowOfTake(1));
  StepBarsOptions o;
  o.mirrors = MirrorMode::Show;
  bars.setOptions(o);
  EXPECT_EQ(bars.rows().size(), graph.takes.size());
  o.mirrors = MirrorMode::Hide;
  bars.setOptions(o);
  EXPECT_EQ(bars.rows().size(), captures);
  EXPECT_EQ(bars.rowOfTake(1), -1) << "a hidden mirror has no row";

  VelocityBandView bands;
  bands.setGraph(graph);
  const auto labels = bands.legendLabels();
  EXPECT_NE(std::find(labels.begin(), labels.end(), std::to_string(captures) + " captures"),
            labels.end());
  VelocityBandOptions bo;
  bo.mirrors = MirrorMode::Show;
  bands.setOptions(bo);
  const auto shown = bands.legendLabels();
  EXPECT_NE(std::find(shown.begin(), shown.end(), std::to_string(graph.takes.size()) + " clips"),
            shown.end());
}

TEST(FigureLegend, ListsOnlyWhatIsDrawn) {
  VelocityBandView derived;
  derived.setGraph(derivedGraph());
  for (const std::string& l : derived.legendLabels()) {
    EXPECT_EQ(l.find("capture"), std::string::npos) << "no capture lines are drawn: " << l;
  }
  TransitionGraph flat = test::sampleWalkRunGraph();
  for (GraphPoint& p : flat.points) p.stdMps = 0, p.minMps = p.maxMps = p.meanMps;
  VelocityBandView bands;
  bands.setGraph(flat);
  for (const std::string& l : bands.legendLabels()) {
    EXPECT_EQ(l.find("std"), std::string::npos) << l;
    EXPECT_EQ(l.find("min/max"), std::string::npos) << l;
  }
  // A synthesis of another transition is not drawn, and the legend does not list it.
  VelocityBandView other;
  other.setGraph(test::sampleWalkRunGraph());
  SynthesisOverlay overlay = test::sampleOverlay(test::sampleWalkRunGraph());
  overlay.origin = "run";
  overlay.target = "stop";
  other.setOverlay(overlay);
  for (const std::string& l : other.legendLabels()) EXPECT_EQ(l.find("synthes"), std::string::npos);
}

TEST(FigureLegend, SynthesisIsDrawnAboveTheRequestedProfile) {
  VelocityBandView view;
  const TransitionGraph g = test::sampleWalkRunGraph();
  view.setGraph(g);
  view.setOverlay(test::sampleOverlay(g));
  const auto labels = view.legendLabels();
  const auto achieved = std::find(labels.begin(), labels.end(), "synthesised");
  const auto requested = std::find(labels.begin(), labels.end(), "requested (scaled mean)");
  ASSERT_NE(achieved, labels.end());
  ASSERT_NE(requested, labels.end());
  // Issue 23: with no error the synthesised line hid under the requested one. It is drawn
  // last (legend order is drawing order); the requested profile's hollow squares, larger than
  // the synthesis's diamonds, stay visible around them.
  EXPECT_GT(achieved - labels.begin(), requested - labels.begin()) << "drawn in legend order";
}

TEST(FigureSkeleton, FramesArePngAtEachPresetsDpi) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const Motion motion = io::loadMotion(test::sourceDir() / "tests/data/bvh/mixed_orders.bvh");
  for (const FigurePreset& preset : figurePresets()) {
    SkeletonView view;
    view.addCharacter(motion);
    ExportOptions options = presetOptions(preset);
    options.heightIn = preset.heightIn;
    options.multiSamples = 0;
    const auto image = renderImage(view, options);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], static_cast<int>(std::lround(preset.widthIn * preset.dpi))) << preset.name;
    EXPECT_EQ(dims[1], static_cast<int>(std::lround(preset.heightIn * preset.dpi))) << preset.name;
    EXPECT_THROW(exportFigure(view, test::tempDir() / "frame.svg", options), std::invalid_argument);
  }
}

class FigureCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir();
    const TransitionGraph graph = test::sampleWalkRunGraph();
    io::writeLookupTable(test::sampleTable({graph, derivedGraph()}), dir_ / "lookup.json");
    std::ofstream(dir_ / "walk_run.json") << test::sampleSynthesisReportJson(graph);
  }
  CliRun render(const std::string& args) const {
    return run(std::string("'") + STEPGRAPH_CLI_PATH + "' render " + args);
  }
  std::string table() const { return "--table '" + dir_.string() + "'"; }
  std::string out(const std::string& name) const {
    return "--out '" + (dir_ / name).string() + "'";
  }
  fs::path dir_;
};

TEST_F(FigureCli, RefusesWrongFigures) {
  STEPGRAPH_REQUIRE_DISPLAY();
  // An overlay of walk > run on run > walk axes: exit 1, nothing written.
  CliRun r = render("bands " + table() + " --from run --to walk --overlay '" +
                    (dir_ / "walk_run.json").string() + "' " + out("wrong.png"));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("walk > run synthesis"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "wrong.png"));
  // The bars of a derived graph: no takes, so no figure, and the source named.
  r = render("bars " + table() + " --from run --to walk " + out("derived.png"));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("--from walk --to run"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "derived.png"));
  // Formats the writer does not produce: usage errors that list the supported ones.
  r = render("bars " + table() + " --from walk --to run " + out("bars.jpg"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("supported: .png, .svg, .pdf"), std::string::npos) << r.out;
  r = render("skeleton '" + (test::sourceDir() / "tests/data/bvh/mixed_orders.bvh").string() +
             "' " + out("frame.svg"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("supported: .png"), std::string::npos) << r.out;
  // A scale on a vector is refused, not ignored; so are two sizes at once.
  r = render("bands " + table() + " --from walk --to run --scale 3 " + out("bands.pdf"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  r = render("bands " + table() + " --from walk --to run --size 800x450 --figure column " +
             out("bands.png"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  r = render("bands " + table() + " --from walk --to run --figure poster " + out("bands.png"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("column, page, slide"), std::string::npos) << r.out;
  r = render("bars " + table() + " --from walk --to run --mirrors twice " + out("bars.png"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
}

TEST_F(FigureCli, PresetsSetThePhysicalSize) {
  STEPGRAPH_REQUIRE_DISPLAY();
  CliRun r = render("bands " + table() + " --from walk --to run --figure column " + out("c.png"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  int dims[3];
  test::readPng(dir_ / "c.png")->GetDimensions(dims);
  EXPECT_EQ(dims[0], 1050);
  r = render("bands " + table() + " --from walk --to run --figure column " + out("c.svg"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream svg(dir_ / "c.svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("width=\"3.5in\""), std::string::npos);
  r = render("bars " + table() + " --from walk --to run --width-in 5 --dpi 200 --color-range 0:6 " +
             out("w.png"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  test::readPng(dir_ / "w.png")->GetDimensions(dims);
  EXPECT_EQ(dims[0], 1000);
}

TEST_F(FigureCli, UnknownHighlightListsTheTakes) {
  STEPGRAPH_REQUIRE_DISPLAY();
  const TransitionGraph graph = test::sampleWalkRunGraph();
  ASSERT_FALSE(graph.takes.empty());
  const CliRun r =
      render("bands " + table() + " --from walk --to run --highlight nobody " + out("h.png"));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("--highlight 'nobody'"), std::string::npos) << r.out;
  for (const TakeAlignment& a : graph.takes) {
    EXPECT_NE(r.out.find(a.take.name()), std::string::npos) << a.take.name() << r.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "h.png"));
}

// A long frame sequence shows a progress bar where a person watches (a terminal: `script`
// gives the command one) and none in a pipe, where it would be noise in a log.
TEST_F(FigureCli, FrameSequenceShowsProgressOnATerminalOnly) {
  STEPGRAPH_REQUIRE_DISPLAY();
  if (!haveTool("script")) GTEST_FAIL() << "script (util-linux) is needed to give a terminal";
  const std::string take = (test::sourceDir() / "tests/data/bvh/mixed_orders.bvh").string();
  const std::string command = std::string("'") + STEPGRAPH_CLI_PATH + "' render skeleton '" + take +
                              "' --frames 0:2:1 --size 320x240 --out '" + (dir_ / "tty").string() +
                              "/'";
  const CliRun onTerminal = run("script -qec \"" + command + "\" /dev/null");
  ASSERT_EQ(onTerminal.exitCode, 0) << onTerminal.out;
  EXPECT_NE(onTerminal.out.find("rendering frames ["), std::string::npos) << onTerminal.out;
  EXPECT_NE(onTerminal.out.find("3/3"), std::string::npos) << onTerminal.out;
  EXPECT_NE(onTerminal.out.find("wrote 3 frames"), std::string::npos) << onTerminal.out;
  const CliRun inPipe =
      run(std::string("'") + STEPGRAPH_CLI_PATH + "' render skeleton '" + take +
          "' --frames 0:2:1 --size 320x240 --out '" + (dir_ / "pipe").string() + "/'");
  ASSERT_EQ(inPipe.exitCode, 0) << inPipe.out;
  EXPECT_EQ(inPipe.out.find('\r'), std::string::npos) << inPipe.out;
  EXPECT_EQ(inPipe.out.find("rendering frames"), std::string::npos) << inPipe.out;
}

// `render skeleton --frame` counts as the studio's timeline does: analysis frames of the take
// prepared as the analysis prepares it (60 per second; 127_04 is a 120 Hz capture).
TEST_F(FigureCli, SkeletonFramesCountAsTheStudioCounts) {
  STEPGRAPH_REQUIRE_DISPLAY();
  STEPGRAPH_REQUIRE_MOCAP();
  const fs::path file = test::mocapDir() / "cmu_asfamc/127/127_04.amc";
  const AnalysisOptions defaults;
  const int frames = pipeline::takeContacts(pipeline::fileTakeSource(file, defaults), defaults)
                         .prepared.frameCount();
  ASSERT_LT(frames, io::loadMotion(file).frameCount());
  const std::string take = "skeleton '" + file.string() + "' --size 320x240 ";
  CliRun r = render(take + "--frame " + std::to_string(frames - 1) + " " + out("last.png"));
  EXPECT_EQ(r.exitCode, 0) << r.out;
  r = render(take + "--frame " + std::to_string(frames) + " " + out("past.png"));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("the timeline has frames 0.." + std::to_string(frames - 1)),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace stepgraph::views
