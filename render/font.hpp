// A tiny built-in bitmap font (printable ASCII, 5 px wide, 7 px cap height, 2 px descenders)
// for pane labels and frame numbers, so no font file is needed. GL-free: it makes an atlas
// bitmap; renderer.cpp uploads it. Not for: text layout beyond one line.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace inbetween::render {

inline constexpr int kGlyphWidth = 5;    // pixels of ink per glyph column
inline constexpr int kGlyphHeight = 9;   // 7 rows above the baseline + 2 descender rows
inline constexpr int kCellWidth = 6;     // advance per character at scale 1
inline constexpr int kCellHeight = 10;   // line height at scale 1
inline constexpr int kAtlasColumns = 16;
inline constexpr int kAtlasRows = 6;     // 96 cells: ASCII 32 .. 127 (127 draws as '?')

struct FontAtlas {
  int width = 0, height = 0;        // kAtlasColumns * kCellWidth, kAtlasRows * kCellHeight
  std::vector<std::uint8_t> coverage;  // width * height, row 0 at the top, 255 = ink
};

FontAtlas make_font_atlas();

// Cell index of a character in the atlas (non-printable → '?').
int glyph_cell(char c);

// Width and height in pixels of one line of text at an integer scale.
inline int text_width_px(std::string_view text, int scale) {
  return static_cast<int>(text.size()) * kCellWidth * scale - (text.empty() ? 0 : scale);
}
inline int text_height_px(int scale) { return kGlyphHeight * scale; }

}  // namespace inbetween::render
