// Sides of joint names and a profile's left/right tables (see sides.hpp).
#include "core/motion/sides.hpp"

#include <cctype>

#include "core/motion/rig_names.hpp"

namespace inbetween {

const char* side_name(Side s) {
  switch (s) {
    case Side::kLeft: return "left";
    case Side::kRight: return "right";
    case Side::kNone: break;
  }
  return "none";
}

Side side_word(std::string_view w) {
  std::string l(w);
  for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "left" || l == "l") return Side::kLeft;
  if (l == "right" || l == "r") return Side::kRight;
  return Side::kNone;
}

namespace {

// The other side's word in the letter case of `word` (all upper, capitalized or all lower).
std::string swapped_word(std::string_view word, Side side) {
  const std::string_view other = side == Side::kLeft ? (word.size() == 1 ? "r" : "right") : (word.size() == 1 ? "l" : "left");
  const bool first_upper = std::isupper(static_cast<unsigned char>(word[0])) != 0;
  const bool all_upper = first_upper && (word.size() == 1 || std::isupper(static_cast<unsigned char>(word[1])) != 0);
  std::string out(other);
  for (size_t i = 0; i < out.size(); ++i)
    if (all_upper || (first_upper && i == 0)) out[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[i])));
  return out;
}

int find_joint(const JointProfile& p, const std::string& name) {
  for (int j = 0; j < p.joint_count(); ++j)
    if (p.joint_names[j] == name) return j;
  return -1;
}

}  // namespace

std::string mirrored_name(std::string_view name) {
  const JointWords w = joint_words(name);
  if (w.side == Side::kNone || w.side_length == 0) return "";
  std::string out(name.substr(0, w.side_at));
  out += swapped_word(name.substr(w.side_at, w.side_length), w.side);
  out += name.substr(w.side_at + w.side_length);
  return out;
}

SidePartners side_partners(const JointProfile& p) {
  SidePartners out;
  out.partner.resize(p.joint_count());
  for (int j = 0; j < p.joint_count(); ++j) {
    out.partner[j] = j;
    const std::string other = mirrored_name(p.joint_names[j]);
    if (other.empty()) continue;
    const int k = find_joint(p, other);
    if (k >= 0) out.partner[j] = k;
    else out.unpaired.push_back(j);
  }
  return out;
}

std::vector<std::pair<int, int>> body_across_pairs(const JointProfile& p) {
  const SidePartners sides = side_partners(p);
  auto pairs_of = [&](std::initializer_list<const char*> bases) {
    std::vector<std::pair<int, int>> out;
    for (const char* base : bases)
      for (int j = 0; j < p.joint_count(); ++j) {
        const JointWords w = joint_words(p.joint_names[j]);
        if (w.side == Side::kRight && w.base == base && sides.partner[j] != j) out.push_back({j, sides.partner[j]});
      }
    return out;
  };
  std::vector<std::pair<int, int>> out = pairs_of({"thigh", "shldr", "upleg", "arm"});
  if (out.empty()) out = pairs_of({"buttock", "collar"});
  return out;
}

}  // namespace inbetween
