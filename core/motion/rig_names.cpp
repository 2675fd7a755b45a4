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

// Words of a name: split at separators and at lower→upper ("UpLeg") and at upper→upper+lower
// ("LHip" → L Hip) boundaries. Digits stay inside words (dropped later).
std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (is_separator(c)) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      continue;
    }
    if (!cur.empty() && upper(c)) {
      const char prev = cur.back();
      const bool next_lower = i + 1 < s.size() && lower(s[i + 1]);
      if (lower(prev) || std::isdigit(static_cast<unsigned char>(prev)) || (upper(prev) && next_lower)) {
        out.push_back(cur);
        cur.clear();
      }
    }
    cur += c;
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

Side side_word(const std::string& w) {
  const std::string l = lowercase(w);
  if (l == "left" || l == "l") return Side::kLeft;
  if (l == "right" || l == "r") return Side::kRight;
  return Side::kNone;
}

// Bases a lone lower-case word may carry behind an "l"/"r" side letter ("lhand", "rthigh").
constexpr std::array<std::string_view, 22> kSideLetterBases = {
    "hand",  "foot",   "thigh",  "shin",  "shldr", "collar", "forearm", "fingers", "thumb", "toe",   "hip",
    "knee",  "ankle",  "elbow",  "wrist", "arm",   "leg",    "upleg",   "upperarm", "shoulder", "clavicle", "buttock"};

std::string drop_prefix(std::string_view name) {
  const size_t cut = name.find_last_of(":|");
  if (cut != std::string_view::npos) name = name.substr(cut + 1);
  const std::string l = lowercase(name);
  // "Bip01 ", "Bip001_", "Bip02": 3ds Max Biped; "DEF-": Blender Rigify; "mixamorig" without ':'.
  if (l.rfind("bip", 0) == 0) {
    size_t i = 3;
    while (i < l.size() && std::isdigit(static_cast<unsigned char>(l[i]))) ++i;
    if (i > 3) return std::string(name.substr(i));
  }
  if (l.rfind("def-", 0) == 0) return std::string(name.substr(4));
  if (l.rfind("mixamorig", 0) == 0) return std::string(name.substr(9));
  return std::string(name);
}

}  // namespace

JointWords joint_words(std::string_view name) {
  std::vector<std::string> w = words(drop_prefix(name));
  JointWords out;
  if (w.size() > 1) {
    if (Side s = side_word(w.front()); s != Side::kNone) {
      out.side = s;
      w.erase(w.begin());
    } else if (Side t = side_word(w.back()); t != Side::kNone) {
      out.side = t;
      w.pop_back();
    }
  }
  for (const auto& word : w)
    for (char c : word)
      if (std::isalpha(static_cast<unsigned char>(c))) out.base += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (out.side == Side::kNone && w.size() == 1 && out.base.size() > 1 && (out.base[0] == 'l' || out.base[0] == 'r')) {
    const std::string rest = out.base.substr(1);
    for (std::string_view b : kSideLetterBases)
      if (rest == b) {
        out.side = out.base[0] == 'l' ? Side::kLeft : Side::kRight;
        out.base = rest;
        break;
      }
  }
  return out;
}

const char* side_name(Side s) {
  switch (s) {
    case Side::kLeft: return "left";
    case Side::kRight: return "right";
    case Side::kNone: break;
  }
  return "none";
}

}  // namespace inbetween
