#include "stepgraph/views/Theme.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace stepgraph::views {

Rgb Rgb::mix(const Rgb& other, double t) const {
  return {r + (other.r - r) * t, g + (other.g - g) * t, b + (other.b - b) * t};
}

Rgb Rgb::fromHex(const std::string& hex) {
  unsigned int rr = 0, gg = 0, bb = 0;
  if (hex.size() != 7 || hex[0] != '#' ||
      std::sscanf(hex.c_str() + 1, "%02x%02x%02x", &rr, &gg, &bb) != 3) {
    throw std::invalid_argument("colour '" + hex + "': expected #rrggbb");
  }
  return {rr / 255.0, gg / 255.0, bb / 255.0};
}

std::string Rgb::hex() const {
  const auto byte = [](double c) {
    return static_cast<unsigned int>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
  };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", byte(r), byte(g), byte(b));
  return buffer;
}

int Theme::fontPx(double pt) const {
  return std::max(1, static_cast<int>(std::lround(pt * scale)));
}

float Theme::px(double sizePx) const {
  if (sizePx <= 0.0) return 0.0f;
  return static_cast<float>(std::max(1.0, sizePx * scale));
}

Theme Theme::scaled(double factor) const {
  Theme t = *this;
  t.scale = scale * factor;
  return t;
}

Theme::ChartSizes Theme::ChartSizes::scaled(double factor) const {
  ChartSizes s = *this;
  for (double* v :
       {&s.titlePt,         &s.subtitlePt, &s.axisTitlePt,   &s.tickPt,          &s.legendPt,
        &s.notePt,          &s.minTextPt,  &s.axisLinePt,    &s.gridLinePt,      &s.tickLengthPt,
        &s.tickGapPt,       &s.meanLinePt, &s.overlayLinePt, &s.requestedLinePt, &s.takeLinePt,
        &s.highlightLinePt, &s.markerPt,   &s.stepOutlinePt, &s.keyBorderPt,     &s.hatchLinePt,
        &s.hatchSpacingPt,  &s.padPt}) {
    *v *= factor;
  }
  return s;
}

Rgb Theme::seriesColour(int index) const {
  // Okabe-Ito without vermillion/orange (reserved for contacts and highlights).
  static const std::array<const char*, 6> kHues = {"#0072b2", "#009e73", "#cc79a7",
                                                   "#56b4e9", "#7a5195", "#4d4d4d"};
  const auto i = static_cast<size_t>(std::abs(index)) % kHues.size();
  return Rgb::fromHex(kHues[i]);
}

Rgb Theme::velocityColour(double t) {
  // Viridis sampled at t = 0, 1/8, ..., 1 (matplotlib's table), linearly interpolated.
  static const std::array<Rgb, 9> kViridis = {
      Rgb{0.267, 0.005, 0.329}, Rgb{0.283, 0.141, 0.458}, Rgb{0.254, 0.265, 0.530},
      Rgb{0.207, 0.372, 0.553}, Rgb{0.128, 0.567, 0.551}, Rgb{0.135, 0.659, 0.518},
      Rgb{0.267, 0.749, 0.441}, Rgb{0.478, 0.821, 0.318}, Rgb{0.993, 0.906, 0.144}};
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * (kViridis.size() - 1);
  const auto i = std::min(static_cast<size_t>(t), kViridis.size() - 2);
  return kViridis[i].mix(kViridis[i + 1], t - static_cast<double>(i));
}

}  // namespace stepgraph::views
