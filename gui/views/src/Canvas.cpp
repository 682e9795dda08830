#include "Canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <type_traits>

#include "CairoText.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::views::figure {

namespace {

thread_local std::string tCurrentFont = kFontFamily;

}  // namespace

const std::string& currentFontFamily() {
  return tCurrentFont;
}

FontScope::FontScope(const std::string& family) : saved_(tCurrentFont) {
  tCurrentFont = family.empty() ? std::string(kFontFamily) : family;
}

FontScope::~FontScope() {
  tCurrentFont = saved_;
}

std::string drawableText(const std::string& text) {
  // The file layer's one UTF-8 check (SafeText.h): every ill-formed byte becomes U+FFFD.
  return io::validUtf8(text);
}

TextExtent measureText(const std::string& rawText, double sizePt, bool bold) {
  // cairo takes UTF-8 only: one invalid byte (a Latin-1 file name, a name cut in the middle of
  // a character) puts the context in an error state in which every later measurement is 0,
  // and every figure after it is laid out on top of itself.
  const std::string text = drawableText(rawText);
  // One scratch context for every measurement; cairo contexts are not thread-safe, and the
  // views are used from one thread at a time, but the CLI and tests may overlap: serialise.
  static std::mutex mutex;
  static cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  static cairo_t* cr = cairo_create(surface);
  const std::lock_guard<std::mutex> lock(mutex);
  selectFont(cr, currentFontFamily(), sizePt, bold);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  TextExtent extent;
  extent.ascentPt = font.ascent;
  extent.descentPt = font.descent;
  if (!text.empty()) {
    cairo_text_extents_t ink;
    cairo_text_extents(cr, text.c_str(), &ink);
    extent.widthPt = ink.x_advance;
  }
  return extent;
}

Canvas::Canvas(double widthPt, double heightPt, Rgb background)
    : widthPt_(widthPt), heightPt_(heightPt), background_(background) {
  report_.widthPt = widthPt;
  report_.heightPt = heightPt;
}

void Canvas::rect(double x, double y, double w, double h, std::optional<Rgb> fill,
                  std::optional<Stroke> stroke) {
  shapes_.emplace_back(RectShape{x, y, w, h, fill, stroke});
}

void Canvas::line(Point a, Point b, const Stroke& stroke) {
  shapes_.emplace_back(PathShape{{a, b}, false, std::nullopt, stroke});
}

void Canvas::polyline(std::vector<Point> points, const Stroke& stroke) {
  if (points.size() < 2) return;
  shapes_.emplace_back(PathShape{std::move(points), false, std::nullopt, stroke});
}

void Canvas::polygon(std::vector<Point> points, const Rgb& fill) {
  if (points.size() < 3) return;
  shapes_.emplace_back(PathShape{std::move(points), true, fill, std::nullopt});
}

void Canvas::marker(Point centre, Marker marker, double sizePt, const Rgb& fill,
                    std::optional<Stroke> stroke) {
  shapes_.emplace_back(MarkerShape{centre, marker, sizePt, fill, stroke});
}

void Canvas::hatch(double x, double y, double w, double h, double spacingPt, const Stroke& stroke) {
  // Lines x + y = c (rising to the right on the page), every spacing along the normal.
  const double step = spacingPt * std::sqrt(2.0);
  for (double c = x + y + step * 0.5; c < x + w + y + h; c += step) {
    const double xa = std::max(x, c - (y + h)), xb = std::min(x + w, c - y);
    if (xb - xa < 1e-6) continue;
    line({xa, c - xa}, {xb, c - xb}, stroke);
  }
}

FigureBox Canvas::text(const std::string& rawText, double x, double y, const TextStyle& style,
                       const std::string& role) {
  const std::string text = drawableText(rawText);
  const TextExtent e = measureText(text, style.sizePt, style.bold);
  const double left = style.h == HAlign::Left     ? x
                      : style.h == HAlign::Centre ? x - e.widthPt / 2
                                                  : x - e.widthPt;
  const double top = style.v == VAlign::Top      ? y
                     : style.v == VAlign::Middle ? y - e.heightPt() / 2
                                                 : y - e.heightPt();
  TextShape shape{text,  left,         top + e.ascentPt,   x, y, style.sizePt, style.bold,
                  false, style.colour, currentFontFamily()};
  shapes_.emplace_back(std::move(shape));
  FigureBox box{role, text, left, top, e.widthPt, e.heightPt(), style.sizePt};
  report_.texts.push_back(box);
  return box;
}

FigureBox Canvas::verticalText(const std::string& rawText, double x, double y,
                               const TextStyle& style, const std::string& role) {
  const std::string text = drawableText(rawText);
  const TextExtent e = measureText(text, style.sizePt, style.bold);
  // Laid out horizontally centred on (x, y), then turned about (x, y).
  TextShape shape{text,
                  x - e.widthPt / 2,
                  y - e.heightPt() / 2 + e.ascentPt,
                  x,
                  y,
                  style.sizePt,
                  style.bold,
                  true,
                  style.colour,
                  currentFontFamily()};
  shapes_.emplace_back(std::move(shape));
  FigureBox box{role,         text,      x - e.heightPt() / 2, y - e.widthPt / 2,
                e.heightPt(), e.widthPt, style.sizePt};
  report_.texts.push_back(box);
  return box;
}

void Canvas::append(const Canvas& other, double dx, double dy) {
  const auto move = [dx, dy](Point& p) {
    p.x += dx;
    p.y += dy;
  };
  for (Shape shape : other.shapes_) {
    std::visit(
        [&](auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, RectShape> || std::is_same_v<T, ClipPush>) {
            s.x += dx;
            s.y += dy;
          } else if constexpr (std::is_same_v<T, PathShape>) {
            for (Point& p : s.points) move(p);
          } else if constexpr (std::is_same_v<T, MarkerShape>) {
            move(s.centre);
          } else if constexpr (std::is_same_v<T, TextShape>) {
            s.baselineX += dx;
            s.baselineY += dy;
            s.anchorX += dx;
            s.anchorY += dy;
          }
        },
        shape);
    shapes_.push_back(std::move(shape));
  }
  for (FigureBox box : other.report_.texts) {
    box.xPt += dx;
    box.yPt += dy;
    report_.texts.push_back(box);
  }
  for (FigureBox box : other.report_.elements) {
    box.xPt += dx;
    box.yPt += dy;
    report_.elements.push_back(box);
  }
}

void Canvas::pushClip(double x, double y, double w, double h) {
  shapes_.emplace_back(ClipPush{x, y, w, h});
}

void Canvas::popClip() {
  shapes_.emplace_back(ClipPop{});
}

void Canvas::element(const std::string& role, const std::string& what, double x, double y, double w,
                     double h) {
  report_.elements.push_back(FigureBox{role, what, x, y, w, h, 0.0});
}

}  // namespace stepgraph::views::figure
