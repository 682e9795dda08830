// SVG of a figure's display list. User units are points (viewBox = the page in pt, width and
// height in inches), so the SVG prints at the figure's physical size. Text stays <text> with
// the font named and placed by the same measurements as the PNG and the PDF.
#include <cstdio>
#include <sstream>
#include <type_traits>

#include "FigureWriters.h"

namespace stepgraph::views::figure {

namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  std::string s = buffer;
  // Trim trailing zeros: smaller files, same numbers.
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string strokeAttributes(const Stroke& s) {
  std::string a = " stroke=\"" + s.colour.hex() + "\" stroke-width=\"" + num(s.widthPt) + "\"";
  switch (s.dash) {
    case Dash::Solid:
      break;
    case Dash::Dashed:
      a += " stroke-dasharray=\"" + num(3.2 * s.widthPt + 1.0) + " " + num(1.8 * s.widthPt + 0.8) +
           "\"";
      break;
    case Dash::Dotted:
      a += " stroke-dasharray=\"0 " + num(2.0 * s.widthPt) + "\" stroke-linecap=\"round\"";
      break;
  }
  return a + " stroke-linejoin=\"round\"";
}

std::string paint(const std::optional<Rgb>& fill, const std::optional<Stroke>& stroke) {
  std::string a = fill ? " fill=\"" + fill->hex() + "\"" : std::string(" fill=\"none\"");
  if (stroke) a += strokeAttributes(*stroke);
  return a;
}

std::string points(const std::vector<Point>& pts) {
  std::string s;
  for (const Point& p : pts) s += num(p.x) + "," + num(p.y) + " ";
  if (!s.empty()) s.pop_back();
  return s;
}

}  // namespace

std::string writeSvg(const Canvas& canvas, const std::string& title) {
  std::ostringstream out;
  const double w = canvas.widthPt(), h = canvas.heightPt();
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(w / 72.0)
      << "in\" height=\"" << num(h / 72.0) << "in\" viewBox=\"0 0 " << num(w) << " " << num(h)
      << "\">\n<title>" << escape(title) << "</title>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\"" << num(h) << "\" fill=\""
      << canvas.background().hex() << "\"/>\n";
  int clipId = 0;
  for (const Shape& shape : canvas.shapes()) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, RectShape>) {
            out << "<rect x=\"" << num(s.x) << "\" y=\"" << num(s.y) << "\" width=\"" << num(s.w)
                << "\" height=\"" << num(s.h) << "\"" << paint(s.fill, s.stroke) << "/>\n";
          } else if constexpr (std::is_same_v<T, PathShape>) {
            out << (s.closed ? "<polygon" : "<polyline") << " points=\"" << points(s.points) << "\""
                << paint(s.fill, s.stroke) << "/>\n";
          } else if constexpr (std::is_same_v<T, MarkerShape>) {
            const double r = s.sizePt / 2, x = s.centre.x, y = s.centre.y;
            if (s.marker == Marker::Circle) {
              out << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r)
                  << "\"" << paint(s.fill, s.stroke) << "/>\n";
            } else if (s.marker == Marker::Diamond) {
              const double d = r * 1.15;
              out << "<polygon points=\""
                  << points({{x, y - d}, {x + d, y}, {x, y + d}, {x - d, y}}) << "\""
                  << paint(s.fill, s.stroke) << "/>\n";
            } else {
              out << "<rect x=\"" << num(x - r) << "\" y=\"" << num(y - r) << "\" width=\""
                  << num(2 * r) << "\" height=\"" << num(2 * r) << "\"" << paint(s.fill, s.stroke)
                  << "/>\n";
            }
          } else if constexpr (std::is_same_v<T, TextShape>) {
            out << "<text x=\"" << num(s.baselineX) << "\" y=\"" << num(s.baselineY)
                << "\" font-family=\"" << escape(s.family)
                << (s.family.find("Serif") != std::string::npos ? ", serif" : ", sans-serif")
                << "\" font-size=\"" << num(s.sizePt) << "\""
                << (s.bold ? " font-weight=\"bold\"" : "") << " fill=\"" << s.colour.hex() << "\"";
            if (s.rotated)
              out << " transform=\"rotate(-90 " << num(s.anchorX) << " " << num(s.anchorY) << ")\"";
            out << " xml:space=\"preserve\">" << escape(s.text) << "</text>\n";
          } else if constexpr (std::is_same_v<T, ClipPush>) {
            ++clipId;
            out << "<clipPath id=\"clip" << clipId << "\"><rect x=\"" << num(s.x) << "\" y=\""
                << num(s.y) << "\" width=\"" << num(s.w) << "\" height=\"" << num(s.h)
                << "\"/></clipPath>\n<g clip-path=\"url(#clip" << clipId << ")\">\n";
          } else {
            out << "</g>\n";
          }
        },
        shape);
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace stepgraph::views::figure
