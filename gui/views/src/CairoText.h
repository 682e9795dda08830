#pragma once
// Font selection shared by text measurement and drawing: the same face, size and (unhinted)
// metrics everywhere, so a label measured for the layout is the label drawn, at any dpi.

#include <cairo.h>

#include <string>

namespace stepgraph::views::figure {

/// Selects a figure font (a fontconfig family) at `sizePt` user units on `cr`, with hinting of
/// metrics off.
void selectFont(cairo_t* cr, const std::string& family, double sizePt, bool bold);

}  // namespace stepgraph::views::figure
