// The paper's published numbers (Tables 1–3), printed beside ours. Keyed by style and f.
#pragma once

#include <string>

namespace inbetween::cli {

struct PaperRow {
  const char* style;
  int frames;
  int train, augmented, test;            // Table 1
  double inter, artn, artn_plus;         // Table 2 (whole transitions)
  double tail_inter, tail_artn, tail_artn_plus;  // Table 3 (index … f)
  int index;
};

inline constexpr PaperRow kPaperRows[] = {
    {"martial", 60, 1721, 6884, 191, 13.17, 5.43, 5.34, 0.34, 0.55, 0.42, 57},
    {"martial", 30, 1732, 6928, 192, 7.72, 3.17, 3.11, 0.58, 0.63, 0.61, 28},
    {"indian", 60, 2985, 11940, 331, 23.86, 16.69, 16.48, 3.28, 5.54, 4.63, 53},
    {"indian", 30, 3006, 12024, 334, 9.90, 8.40, 8.28, 3.05, 3.89, 3.30, 24},
};

inline const PaperRow* paper_row(const std::string& style, int frames) {
  for (const auto& r : kPaperRows)
    if (style == r.style && frames == r.frames) return &r;
  return nullptr;
}

}  // namespace inbetween::cli
