// Pure parsing and theme logic of the views: no display needed.
#include <gtest/gtest.h>

#include "GuiScenes.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/SynthesisReportReader.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SynthesisOverlay.h"
#include "stepgraph/views/Theme.h"

namespace stepgraph::views {
namespace {

TEST(ExportParsing, ImageSizes) {
  const auto size = parseImageSize("1280x720");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->widthPx, 1280);
  EXPECT_EQ(size->heightPx, 720);
  EXPECT_TRUE(parseImageSize("640X480"));
  for (const char* bad :
       {"", "1280", "x720", "1280x", "12x720", "1280x720x3", "-5x10", "axb", "99999x100"}) {
    EXPECT_FALSE(parseImageSize(bad)) << bad;
  }
}

TEST(ExportParsing, FrameRanges) {
  auto r = parseFrameRange("10:50:5");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 10);
  EXPECT_EQ(r->last, 50);
  EXPECT_EQ(r->step, 5);
  r = parseFrameRange("7");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 7);
  EXPECT_EQ(r->last, -1);
  r = parseFrameRange("3::2");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->last, -1);
  EXPECT_EQ(r->step, 2);
  for (const char* bad : {"", "a:b", "5:2", "1:9:0", "1:9:-1", "1:2:3:4", "-1:5"}) {
    EXPECT_FALSE(parseFrameRange(bad)) << bad;
  }
}

TEST(ExportParsing, FormatsByExtension) {
  EXPECT_EQ(exportFormatFor("a/b.png"), ExportFormat::Png);
  EXPECT_EQ(exportFormatFor("B.SVG"), ExportFormat::Svg);
  EXPECT_EQ(exportFormatFor("c.pdf"), ExportFormat::Pdf);
  try {
    exportFormatFor("figure.jpg");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("figure.jpg"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".svg"), std::string::npos);
  }
}

TEST(Theme, ScaleMultipliesSizesNotColours) {
  const Theme base = Theme::standard();
  const Theme print = base.scaled(3.0);
  EXPECT_EQ(print.fontPx(base.titleFontPt), 3 * base.fontPx(base.titleFontPt));
  EXPECT_FLOAT_EQ(print.px(2.0), 6.0f);
  EXPECT_EQ(print.mean.hex(), base.mean.hex());
  EXPECT_EQ(base.scaled(0.01).fontPx(12), 1);  // never zero
}

TEST(Theme, PaletteKeepsHighlightsUnambiguous) {
  const Theme t = Theme::standard();
  for (int i = 0; i < 12; ++i) {
    EXPECT_NE(t.seriesColour(i).hex(), t.contact.hex());
    EXPECT_NE(t.seriesColour(i).hex(), t.highlight.hex());
  }
  EXPECT_NE(t.seriesColour(0).hex(), t.seriesColour(1).hex());
}

TEST(Theme, VelocityColoursGetLighterWithSpeed) {
  // Viridis is monotone in lightness: the speed encoding survives greyscale printing.
  double previous = -1.0;
  for (int i = 0; i <= 20; ++i) {
    const Rgb c = Theme::velocityColour(i / 20.0);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, previous) << i;
    previous = luma;
  }
  EXPECT_EQ(Theme::velocityColour(-3).hex(), Theme::velocityColour(0).hex());
  EXPECT_EQ(Theme::velocityColour(7).hex(), Theme::velocityColour(1).hex());
}

TEST(Theme, HexRoundTripAndErrors) {
  EXPECT_EQ(Rgb::fromHex("#0b3d91").hex(), "#0b3d91");
  EXPECT_THROW(Rgb::fromHex("0b3d91"), std::invalid_argument);
  EXPECT_THROW(Rgb::fromHex("#0b3d9"), std::invalid_argument);
}

TEST(SynthesisOverlay, ReadsTheReportSchema) {
  const TransitionGraph graph = test::sampleWalkRunGraph();
  const SynthesisOverlay overlay = test::sampleOverlay(graph);
  EXPECT_EQ(overlay.origin, "walk");
  EXPECT_EQ(overlay.target, "run");
  ASSERT_EQ(overlay.achieved.alignedStep.size(), graph.points.size());
  EXPECT_EQ(overlay.requested.alignedStep.size(), graph.points.size());
  EXPECT_EQ(overlay.linear.alignedStep.size(), graph.points.size());
  EXPECT_EQ(overlay.achieved.alignedStep.front(), graph.points.front().alignedStep);
  EXPECT_NEAR(overlay.requested.speedMps.back(), graph.points.back().meanMps * 1.06, 1e-9);
  EXPECT_NE(overlay.description.find("lambda 1.060"), std::string::npos);
}

TEST(SynthesisOverlay, RejectsBadReportsWithFileAndReason) {
  const auto message = [](const std::string& text) {
    try {
      io::synthesisOverlayFromJson(text, "r.json");
    } catch (const io::ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{\n\"schema\": \"stepgraph.synthesis/1\",\n \"steps\": [ }").find("r.json:3"),
            std::string::npos);
  EXPECT_NE(message("{\"schema\": \"other/2\", \"steps\": []}").find("schema 'other/2'"),
            std::string::npos);
  EXPECT_NE(message("{\"schema\": \"stepgraph.synthesis/1\"}").find("no \"steps\""),
            std::string::npos);
  EXPECT_NE(message("{\"schema\": \"stepgraph.synthesis/1\", \"steps\": [{\"step\": 0}]}")
                .find("aligned_step"),
            std::string::npos);
  EXPECT_NE(message("{\"schema\": \"stepgraph.synthesis/1\", \"steps\": [{\"aligned_step\": 0}]}")
                .find("achieved_mps"),
            std::string::npos);
  EXPECT_NE(message("[1, 2]").find("JSON object"), std::string::npos);
  // Strict like io's other readers: a key twice, a speed that is no number, text that is no
  // UTF-8 (the views' own parser took the last copy, skipped the speed, and read the bytes).
  EXPECT_NE(message("{\"schema\": \"stepgraph.synthesis/1\", \"schema\": \"x\", \"steps\": []}")
                .find("duplicate key"),
            std::string::npos);
  EXPECT_NE(message("{\"schema\": \"stepgraph.synthesis/1\", \"steps\": [{\"aligned_step\": 0, "
                    "\"achieved_mps\": \"fast\"}]}")
                .find("steps[0].achieved_mps: expected a speed"),
            std::string::npos);
  EXPECT_NE(message("{\"schema\": \"stepgraph.synthesis/1\", \"origin\": \"\xff\", \"steps\": []}")
                .find("r.json"),
            std::string::npos);
}

}  // namespace
}  // namespace stepgraph::views
