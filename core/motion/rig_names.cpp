// Joint-name reading for the rig mapper (see rig_names.hpp).
#include "core/motion/rig_names.hpp"

#include <array>
#include <cctype>
#include <vector>

namespace inbetween {
namespace {

bool is_separator(char c) { return c == ' ' || c == '.' || c == '_' || c == '-' || c == ':' || c == '\t'; }
bool upper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool lower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A word of a name and where it starts in the name (characters).
struct Word {
  std::string text;
  size_t at = 0;
};

// Words of a name: split at separators and at lower→upper ("UpLeg") and at upper→upper+lower
// ("LHip" → L Hip) boundaries. Digits stay inside words (dropped later). `offset` is added to
// every word's position (the length of a dropped prefix).
std::vector<Word> words(std::string_view s, size_t offset) {
  std::vector<Word> out;
  Word cur;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (is_separator(c)) {
      if (!cur.text.empty()) out.push_back(cur);
      cur = {};
      continue;
    }
    if (!cur.text.empty() && upper(c)) {
      const char prev = cur.text.back();
      const bool next_lower = i + 1 < s.size() && lower(s[i + 1]);
      if (lower(prev) || std::isdigit(static_cast<unsigned char>(prev)) || (upper(prev) && next_lower)) {
        out.push_back(cur);
        cur = {};
      }
    }
    if (cur.text.empty()) cur.at = offset + i;
    cur.text += c;
  }
  if (!cur.text.empty()) out.push_back(cur);
  return out;
}

// Bases a lone lower-case word may carry behind an "l"/"r" side letter ("lhand", "rthigh").
constexpr std::array<std::string_view, 22> kSideLetterBases = {
    "hand",  "foot",   "thigh",  "shin",  "shldr", "collar", "forearm", "fingers", "thumb", "toe",   "hip",
    "knee",  "ankle",  "elbow",  "wrist", "arm",   "leg",    "upleg",   "upperarm", "shoulder", "clavicle", "buttock"};

// How many leading characters of the name are a namespace or a rig prefix.
size_t prefix_length(std::string_view name) {
  const size_t cut = name.find_last_of(":|");
  const size_t ns = cut == std::string_view::npos ? 0 : cut + 1;
  const std::string l = lowercase(name.substr(ns));
  // "Bip01 ", "Bip001_", "Bip02": 3ds Max Biped; "DEF-": Blender Rigify; "mixamorig" without ':'.
  if (l.rfind("bip", 0) == 0) {
    size_t i = 3;
    while (i < l.size() && std::isdigit(static_cast<unsigned char>(l[i]))) ++i;
    if (i > 3) return ns + i;
  }
  if (l.rfind("def-", 0) == 0) return ns + 4;
  if (l.rfind("mixamorig", 0) == 0) return ns + 9;
  return ns;
}

}  // namespace

JointWords joint_words(std::string_view name) {
  const size_t prefix = prefix_length(name);
  std::vector<Word> w = words(name.substr(prefix), prefix);
  JointWords out;
  auto take_side = [&](const Word& word, Side s) {
    out.side = s;
    out.side_at = word.at;
    out.side_length = word.text.size();
  };
  if (w.size() > 1) {
    if (Side s = side_word(w.front().text); s != Side::kNone) {
      take_side(w.front(), s);
      w.erase(w.begin());
    } else if (Side t = side_word(w.back().text); t != Side::kNone) {
      take_side(w.back(), t);
      w.pop_back();
    }
  }
  for (const auto& word : w)
    for (char c : word.text)
      if (std::isalpha(static_cast<unsigned char>(c))) out.base += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (out.side == Side::kNone && w.size() == 1 && out.base.size() > 1 && (out.base[0] == 'l' || out.base[0] == 'r')) {
    const std::string rest = out.base.substr(1);
    for (std::string_view b : kSideLetterBases)
      if (rest == b && std::isalpha(static_cast<unsigned char>(w[0].text[0]))) {
        out.side = out.base[0] == 'l' ? Side::kLeft : Side::kRight;
        out.side_at = w[0].at;
        out.side_length = 1;
        out.base = rest;
        break;
      }
  }
  return out;
}

}  // namespace inbetween
