#pragma once
// One visual theme for every view: colours, fonts and line widths chosen to read both on screen
// and in print (white background, dark text, a colour-blind-safe palette that survives
// greyscale). Sizes are given at scale 1 (a 96-dpi screen); `scale` multiplies every font size,
// line width and marker size, so a figure rendered at twice the pixels with scale 2 looks the
// same, only sharper. Views never hard-code a colour or a size: they ask the theme.

#include <string>

namespace stepgraph::views {

/// A colour with components in [0, 1].
struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
  /// Mix with `other`: t = 0 gives *this, t = 1 gives `other`.
  Rgb mix(const Rgb& other, double t) const;
  /// From "#rrggbb" (throws std::invalid_argument otherwise).
  static Rgb fromHex(const std::string& hex);
  std::string hex() const;
};

struct Theme {
  /// Multiplies font sizes, line widths and marker sizes (print resolution, HiDPI screens).
  double scale = 1.0;

  // Fonts. VTK embeds Arial, Courier and Times; vector exports map them to the PDF base fonts
  // (Helvetica, Courier, Times), so text stays text and needs no embedding.
  std::string fontFamily = "Arial";
  double titleFontPt = 17.0;
  double axisTitleFontPt = 14.0;
  double tickLabelFontPt = 12.0;
  double legendFontPt = 12.0;
  double annotationFontPt = 12.0;
  /// The font of the chart figures (a fontconfig family: DejaVu Sans, Liberation Sans or
  /// Liberation Serif, see FigureLook.h's figureFonts()).
  std::string chartFont = "DejaVu Sans";

  // Lines and markers, in pixels at scale 1.
  double axisLineWidthPx = 1.2;
  double gridLineWidthPx = 1.0;
  double meanLineWidthPx = 2.6;
  double overlayLineWidthPx = 2.4;
  double takeLineWidthPx = 1.0;
  double highlightLineWidthPx = 2.6;
  double markerSizePx = 7.0;
  double stepOutlineWidthPx = 0.8;
  double keyStepOutlineWidthPx = 2.6;

  // Surfaces.
  Rgb background = Rgb::fromHex("#ffffff");
  Rgb panelBackground = Rgb::fromHex("#ffffff");
  Rgb text = Rgb::fromHex("#1a1a1a");
  Rgb axis = Rgb::fromHex("#404040");
  Rgb grid = Rgb::fromHex("#e3e3e3");

  // Charts (Okabe-Ito hues: distinct for the common colour-vision deficiencies). Lightness
  // carries the layers apart where hue cannot (greyscale print, deuteranopia): the two bands
  // are light fills, every line over them is dark, and the lines differ in style and marker
  // too (mean solid with circles, synthesised solid with diamonds, requested dotted with
  // hollow squares, baseline dashed). tests/gui/FigureTest.cpp checks the rasterised figure.
  Rgb mean = Rgb::fromHex("#0b3d91");       ///< mean velocity line
  Rgb band = Rgb::fromHex("#dce9f5");       ///< min/max band fill
  Rgb stdBand = Rgb::fromHex("#a9c9e8");    ///< +-1 std band fill
  Rgb takeLine = Rgb::fromHex("#8c8c8c");   ///< thin per-take lines
  Rgb highlight = Rgb::fromHex("#d55e00");  ///< highlighted take, key steps (vermillion)
  Rgb synthesis = Rgb::fromHex("#006e50");  ///< synthesised profile (dark bluish green)
  Rgb requested = Rgb::fromHex("#000000");  ///< requested profile: black dots, hollow squares
  Rgb baseline = Rgb::fromHex("#9c3d74");   ///< linear baseline (dark reddish purple)
  Rgb window = Rgb::fromHex("#fff4d6");     ///< kept window behind the aligned panel
  Rgb stepOutline = Rgb::fromHex("#ffffff");
  double bandOpacity = 1.0;   ///< bands are drawn opaque (stacked) so print matches screen
  double droppedFade = 0.78;  ///< dropped steps are mixed this far toward the background

  /// Chart figures, in points at the figure's final (printed) size: about the sizes journals
  /// ask for and matplotlib's defaults give (8 pt ticks, 9 pt labels). `scale` multiplies
  /// them (the slide preset uses larger type); the figure's dpi does not (it only adds pixels).
  struct ChartSizes {
    double titlePt = 10.0, subtitlePt = 8.0, axisTitlePt = 9.0, tickPt = 8.0, legendPt = 8.0;
    double notePt = 9.0;
    double minTextPt = 7.0;  ///< nothing is drawn smaller (take names shrink down to it)
    double axisLinePt = 0.6, gridLinePt = 0.35, tickLengthPt = 3.0, tickGapPt = 2.5;
    double meanLinePt = 1.5, overlayLinePt = 1.3, requestedLinePt = 1.6, takeLinePt = 0.5;
    double highlightLinePt = 1.4, markerPt = 3.6;
    double stepOutlinePt = 0.4, keyBorderPt = 1.0, hatchLinePt = 0.6, hatchSpacingPt = 2.0;
    double padPt = 5.0;  ///< space around the figure and between its blocks
    ChartSizes scaled(double factor) const;
  };
  ChartSizes chart;
  /// chart.scaled(scale): the sizes a figure draws with.
  ChartSizes chartSizes() const { return chart.scaled(scale); }

  // 3D scenes.
  Rgb sceneBackgroundTop = Rgb::fromHex("#f4f6f9");
  Rgb sceneBackgroundBottom = Rgb::fromHex("#dfe4ea");
  Rgb ground = Rgb::fromHex("#fbfbfc");
  Rgb gridMinor = Rgb::fromHex("#c9ced6");
  Rgb gridMajor = Rgb::fromHex("#9aa2ad");
  Rgb contact = Rgb::fromHex("#d55e00");
  double boneRadiusM = 0.022;
  double jointRadiusM = 0.032;
  double contactMarkerRadiusM = 0.09;

  /// Font size in VTK points (= pixels) after scaling.
  int fontPx(double pt) const;
  /// A width or size in pixels after scaling (never below 1 for widths > 0).
  float px(double sizePx) const;
  /// The same theme at another scale (keeps every colour).
  Theme scaled(double factor) const;

  /// Colour of the i-th character / series: distinct hues, none equal to `contact` or
  /// `highlight` so that highlighted things stay unambiguous.
  Rgb seriesColour(int index) const;
  /// The fixed velocity scale of every chart (step colours, band axes), so that figures can be
  /// compared side by side; a figure extends it only for a speed beyond it.
  static constexpr double kSpeedScaleMinMps = 0.0;
  static constexpr double kSpeedScaleMaxMps = 5.0;

  /// Sequential colour map for step velocity (viridis: perceptually uniform, monotone in
  /// lightness, so it also reads in greyscale). t is clamped to [0, 1].
  static Rgb velocityColour(double t);

  /// The default theme (the only one; print and screen share it on purpose).
  static Theme standard() { return Theme{}; }
};

}  // namespace stepgraph::views
