#pragma once
// The file of a font family, through fontconfig: VTK's text (the 3D views' labels) draws from a
// font file, so the skeleton figure uses the charts' font (Theme::chartFont) rather than VTK's
// built-in Arial.

#include <string>

namespace stepgraph::views::figure {

/// The file fontconfig gives for `family` (bold or regular); empty when none matches it.
std::string fontFile(const std::string& family, bool bold);

}  // namespace stepgraph::views::figure
