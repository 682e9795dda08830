#pragma once
// The display list of a chart figure: shapes and text in points, origin at the top left, y
// down (the convention of PDF pages once flipped, of SVG and of cairo). The layout engine fills
// it once; the PNG, PDF and SVG writers and the on-screen view all draw the same list, so what
// a figure looks like does not depend on the output format.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "stepgraph/views/FigureReport.h"
#include "stepgraph/views/Theme.h"

namespace stepgraph::views::figure {

enum class Dash { Solid, Dashed, Dotted };

struct Stroke {
  Rgb colour;
  double widthPt = 0.5;
  Dash dash = Dash::Solid;
};

struct Point {
  double x = 0.0, y = 0.0;
};

struct RectShape {
  double x = 0, y = 0, w = 0, h = 0;
  std::optional<Rgb> fill;
  std::optional<Stroke> stroke;  ///< centred on the edge
};

struct PathShape {
  std::vector<Point> points;
  bool closed = false;
  std::optional<Rgb> fill;
  std::optional<Stroke> stroke;
};

enum class Marker { Circle, Diamond, Square };
struct MarkerShape {
  Point centre;
  Marker marker = Marker::Circle;
  double sizePt = 4.0;  ///< the marker's full width
  Rgb fill;
  std::optional<Stroke> stroke;
};

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Bottom };

/// The default font of the chart figures (DejaVu Sans: Debian's fonts-dejavu-core; the PDF
/// embeds it, the SVG names it). A figure may ask for another (Theme::chartFont).
constexpr const char* kFontFamily = "DejaVu Sans";

/// The font measureText() and Canvas::text() use on this thread: the default, or the one a
/// FontScope sets while a figure is laid out (the layout code measures text everywhere; one
/// scope per figure keeps every measurement and every drawn text in the same face).
const std::string& currentFontFamily();
class FontScope {
 public:
  explicit FontScope(const std::string& family);
  ~FontScope();
  FontScope(const FontScope&) = delete;
  FontScope& operator=(const FontScope&) = delete;

 private:
  std::string saved_;
};

struct TextShape {
  std::string text;                     ///< UTF-8
  double baselineX = 0, baselineY = 0;  ///< start of the baseline before rotation
  double anchorX = 0, anchorY = 0;      ///< rotation centre
  double sizePt = 8.0;
  bool bold = false;
  bool rotated = false;  ///< 90 degrees counter-clockwise (a y-axis title)
  Rgb colour;
  std::string family = kFontFamily;  ///< the figure's font (FontScope when it was placed)
};

struct ClipPush {
  double x = 0, y = 0, w = 0, h = 0;
};
struct ClipPop {};

using Shape = std::variant<RectShape, PathShape, MarkerShape, TextShape, ClipPush, ClipPop>;

/// Extent of a text in points (font extents, not ink: boxes of one size line up).
struct TextExtent {
  double widthPt = 0.0, ascentPt = 0.0, descentPt = 0.0;
  double heightPt() const { return ascentPt + descentPt; }
};

/// `text` with every byte that is not well-formed UTF-8 replaced by U+FFFD: what the figure
/// draws and measures (cairo, SVG and PDF all need UTF-8).
std::string drawableText(const std::string& text);
/// Measures with the same font engine (cairo + FreeType, unhinted metrics) that draws the
/// PNG and the PDF, so measured layout and drawn text agree at every size.
TextExtent measureText(const std::string& text, double sizePt, bool bold = false);

struct TextStyle {
  double sizePt = 8.0;
  bool bold = false;
  Rgb colour;
  HAlign h = HAlign::Left;
  VAlign v = VAlign::Top;
};

class Canvas {
 public:
  Canvas(double widthPt, double heightPt, Rgb background);

  double widthPt() const { return widthPt_; }
  double heightPt() const { return heightPt_; }
  const Rgb& background() const { return background_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  const FigureReport& report() const { return report_; }

  void rect(double x, double y, double w, double h, std::optional<Rgb> fill,
            std::optional<Stroke> stroke = std::nullopt);
  void line(Point a, Point b, const Stroke& stroke);
  void polyline(std::vector<Point> points, const Stroke& stroke);
  void polygon(std::vector<Point> points, const Rgb& fill);
  void marker(Point centre, Marker marker, double sizePt, const Rgb& fill,
              std::optional<Stroke> stroke = std::nullopt);
  /// Diagonal hatch lines clipped to a rectangle (computed here, so every writer draws the
  /// same segments).
  void hatch(double x, double y, double w, double h, double spacingPt, const Stroke& stroke);
  /// Text anchored at (x, y) by the style's alignment; returns its box. `role` goes into the
  /// report.
  FigureBox text(const std::string& text, double x, double y, const TextStyle& style,
                 const std::string& role);
  /// A y-axis title: rotated 90 degrees, centred on (x, y).
  FigureBox verticalText(const std::string& text, double x, double y, const TextStyle& style,
                         const std::string& role);
  /// Draws another canvas's shapes (and records its report) moved by (dx, dy): a panel of a
  /// multi-panel figure.
  void append(const Canvas& other, double dx, double dy);
  void pushClip(double x, double y, double w, double h);
  void popClip();
  /// Records a non-text element (plot area, swatch, key step) in the report.
  void element(const std::string& role, const std::string& what, double x, double y, double w,
               double h);

 private:
  double widthPt_, heightPt_;
  Rgb background_;
  std::vector<Shape> shapes_;
  FigureReport report_;
};

}  // namespace stepgraph::views::figure
