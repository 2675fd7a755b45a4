// Rig mapping (see rig_mapping.hpp): the aliases file, the name and structural rules (the
// hierarchy queries and the structural fallback are in rig_structure.hpp) and the user's mapping
// file.
#include "core/motion/rig_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <utility>

#include "core/io/json.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/rig_names.hpp"
#include "core/motion/rig_plausibility.hpp"
#include "core/motion/rig_structure.hpp"

namespace inbetween {

extern const char* const kCmuAclstm22AliasesJson;  // generated from assets/profiles/

const std::vector<std::string>* JointAliases::find(std::string_view base) const {
  for (const auto& [b, list] : by_base)
    if (b == base) return &list;
  return nullptr;
}

Result<JointAliases> parse_joint_aliases(std::string_view json_text, const std::string& source) {
  auto doc = parse_json(json_text);
  if (!doc) return Error{source + ": " + doc.message()};
  const Json* profile = doc->find("profile");
  if (!profile || !profile->is_string()) return Error{source + ": field \"profile\" must be a string"};
  const Json* aliases = doc->find("aliases");
  if (!aliases || !aliases->is_object()) return Error{source + ": field \"aliases\" must be an object"};
  JointAliases out;
  out.profile = profile->as_string();
  for (const auto& [base, list] : aliases->as_object()) {
    if (!list.is_array()) return Error{source + ": aliases." + base + " must be an array of strings"};
    std::vector<std::string> names;
    for (const Json& a : list.as_array()) {
      if (!a.is_string() || a.as_string().empty() ||
          !std::all_of(a.as_string().begin(), a.as_string().end(), [](char c) { return c >= 'a' && c <= 'z'; }))
        return Error{source + ": aliases." + base + ": every alias must be lower-case letters a-z"};
      names.push_back(a.as_string());
    }
    out.by_base.emplace_back(base, std::move(names));
  }
  return out;
}

const JointAliases& cmu_aclstm_22_aliases() {
  static const JointAliases aliases = [] {
    auto a = parse_joint_aliases(kCmuAclstm22AliasesJson, "assets/profiles/cmu-aclstm-22.aliases.json");
    assert(a && "the embedded aliases file is checked by the tests");
    return a ? *a : JointAliases{};
  }();
  return aliases;
}

const char* mapped_by_name(MappedBy m) {
  switch (m) {
    case MappedBy::kName: return "name";
    case MappedBy::kAlias: return "alias";
    case MappedBy::kStructure: return "structure";
    case MappedBy::kUser: return "user";
    case MappedBy::kVirtual: return "virtual";
    case MappedBy::kMissing: break;
  }
  return "missing";
}

Result<UserMapping> parse_user_mapping(std::string_view json_text, const std::string& source) {
  auto doc = parse_json(json_text);
  if (!doc) return Error{source + ": " + doc.message()};
  if (!doc->is_object()) return Error{source + ": a mapping file is a JSON object {\"joints\": {...}}"};
  const Json* joints = doc->find("joints");
  if (!joints || !joints->is_object())
    return Error{source + ": field \"joints\" must be an object {\"<profile joint>\": \"<file joint>\" or null}"};
  UserMapping m;
  m.source = source;
  for (const auto& [k, v] : joints->as_object()) {
    if (v.is_null())
      m.joints.emplace_back(k, "");
    else if (v.is_string() && !v.as_string().empty())
      m.joints.emplace_back(k, v.as_string());
    else
      return Error{source + ": joints." + k + " must be a joint name of the file or null"};
  }
  return m;
}

Result<UserMapping> read_user_mapping(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path.string() + ": cannot read"};
  return parse_user_mapping(text.str(), path.string());
}

bool RigMapping::by_name() const {
  return !how.empty() && std::all_of(how.begin(), how.end(), [](MappedBy m) { return m == MappedBy::kName; });
}

int RigMapping::count(MappedBy m) const { return static_cast<int>(std::count(how.begin(), how.end(), m)); }

bool may_be_virtual(const JointProfile& profile, int k) {
  if (k <= 0 || k >= profile.joint_count()) return false;
  const std::string base = joint_words(profile.joint_names[k]).base;
  return base == "collar" || base == "buttock" || base == "neck";
}

namespace {

using namespace rig_structure;

// Found joints per profile base word and side ("shldr" right, ...), with how each was found.
struct Found {
  int joint = -1;
  MappedBy how = MappedBy::kMissing;
};
struct Roles {
  Found hip, chest, neck, head;
  Found collar[2], shldr[2], forearm[2], hand[2], buttock[2], thigh[2], shin[2], foot[2], footend[2];
  const Found* role(const JointWords& w) const {
    const int s = w.side == Side::kLeft ? 1 : 0;
    if (w.side == Side::kNone) {
      if (w.base == "hip") return &hip;
      if (w.base == "chest") return &chest;
      if (w.base == "neck") return &neck;
      if (w.base == "head") return &head;
      return nullptr;
    }
    if (w.base == "collar") return &collar[s];
    if (w.base == "shldr") return &shldr[s];
    if (w.base == "forearm") return &forearm[s];
    if (w.base == "hand") return &hand[s];
    if (w.base == "buttock") return &buttock[s];
    if (w.base == "thigh") return &thigh[s];
    if (w.base == "shin") return &shin[s];
    if (w.base == "foot") return &foot[s];
    if (w.base == "footend") return &footend[s];
    return nullptr;
  }
};

Roles find_roles(const Tree& t, const Clip& clip, const JointAliases& aliases, double neck_fraction) {
  Roles r;
  auto A = [&](const char* base) { return aliases.find(base); };
  auto any = [](int) { return true; };
  auto tag = [&](int j, const char* base, MappedBy otherwise) {
    if (j < 0) return Found{};
    const auto* list = A(base);
    const bool alias = list && std::find(list->begin(), list->end(), t.words(j).base) != list->end();
    return Found{j, alias ? MappedBy::kAlias : otherwise};
  };
  const Side sides[2] = {Side::kRight, Side::kLeft};
  // The name pass: forearm and thigh by alias, the joints below them by alias below them; an End
  // Site stands for a hand or foot no name gives.
  Limbs limbs;
  Limbs how;  // MappedBy per role, as int
  auto set = [&](int* role, int* role_how, int j, MappedBy m) {
    *role = j;
    *role_how = j < 0 ? static_cast<int>(MappedBy::kMissing) : static_cast<int>(m);
  };
  for (int s = 0; s < 2; ++s) {
    set(&limbs.forearm[s], &how.forearm[s], find_alias(t, sides[s], A("forearm"), any), MappedBy::kAlias);
    const int fa = limbs.forearm[s];
    set(&limbs.hand[s], &how.hand[s], find_alias(t, sides[s], A("hand"), [&](int j) { return t.below(j, fa); }), MappedBy::kAlias);
    if (limbs.hand[s] < 0) set(&limbs.hand[s], &how.hand[s], end_site_below(t, fa), MappedBy::kStructure);
    set(&limbs.thigh[s], &how.thigh[s], find_alias(t, sides[s], A("thigh"), any), MappedBy::kAlias);
    const int th = limbs.thigh[s];
    set(&limbs.shin[s], &how.shin[s], find_alias(t, sides[s], A("shin"), [&](int j) { return t.below(j, th); }), MappedBy::kAlias);
    const int sh = limbs.shin[s];
    set(&limbs.foot[s], &how.foot[s], find_alias(t, sides[s], A("foot"), [&](int j) { return t.below(j, sh); }), MappedBy::kAlias);
    if (limbs.foot[s] < 0) set(&limbs.foot[s], &how.foot[s], end_site_below(t, sh), MappedBy::kStructure);
  }
  // The structural fallback, per limb: a limb the names did not find whole takes the structure's
  // joints for the roles the names left empty, when the structure's limb holds the joints the
  // names found in the same roles.
  if (!limbs.complete() && clip.frame_count() > 0) {
    JointPositions frame0(1, 3 * t.size());
    forward_kinematics_frame(clip.skeleton, clip.channels.row(0).data(), frame0.data());
    int struct_hip = -1, struct_chest = -1;
    const Limbs st = structural_limbs(t, frame0, &struct_hip, &struct_chest);
    auto fill = [&](int* role, int* role_how, int found) {
      if (*role < 0 && found >= 0) set(role, role_how, found, MappedBy::kStructure);
    };
    auto agrees = [](std::initializer_list<std::pair<int, int>> named_and_structural) {
      for (auto [named, structural] : named_and_structural)
        if (named >= 0 && named != structural) return false;
      return true;
    };
    for (int s = 0; s < 2; ++s) {
      if ((limbs.forearm[s] < 0 || limbs.hand[s] < 0) &&
          agrees({{limbs.forearm[s], st.forearm[s]}, {limbs.hand[s], st.hand[s]}})) {
        fill(&limbs.shldr[s], &how.shldr[s], st.shldr[s]);
        fill(&limbs.forearm[s], &how.forearm[s], st.forearm[s]);
        fill(&limbs.hand[s], &how.hand[s], st.hand[s]);
      }
      if ((limbs.thigh[s] < 0 || limbs.shin[s] < 0 || limbs.foot[s] < 0) &&
          agrees({{limbs.thigh[s], st.thigh[s]}, {limbs.shin[s], st.shin[s]}, {limbs.foot[s], st.foot[s]}})) {
        fill(&limbs.thigh[s], &how.thigh[s], st.thigh[s]);
        fill(&limbs.shin[s], &how.shin[s], st.shin[s]);
        fill(&limbs.foot[s], &how.foot[s], st.foot[s]);
      }
    }
  }
  auto found = [](int j, int m) { return Found{j, j < 0 ? MappedBy::kMissing : static_cast<MappedBy>(m)}; };
  for (int s = 0; s < 2; ++s) {
    r.forearm[s] = found(limbs.forearm[s], how.forearm[s]);
    r.hand[s] = found(limbs.hand[s], how.hand[s]);
    r.thigh[s] = found(limbs.thigh[s], how.thigh[s]);
    r.shin[s] = found(limbs.shin[s], how.shin[s]);
    r.foot[s] = found(limbs.foot[s], how.foot[s]);
  }
  // Chest: where the two arms meet; a rig without arms: by name.
  int chest = t.lca(limbs.forearm[0], limbs.forearm[1]);
  if (chest >= 0) r.chest = tag(chest, "chest", MappedBy::kStructure);
  else if ((chest = find_alias(t, Side::kNone, A("chest"), any)) >= 0) r.chest = {chest, MappedBy::kAlias};
  // Head: by name below the chest, else the deepest joint of the chest's branch that holds no arm.
  int head = find_alias(t, Side::kNone, A("head"), [&](int j) { return chest < 0 || t.below(j, chest); });
  MappedBy head_how = MappedBy::kAlias;
  if (head < 0 && chest >= 0) {
    int branch = -1;  // the chest's longest branch that holds no arm
    for (int c : t.children(chest)) {
      const bool arm = c == limbs.forearm[0] || c == limbs.forearm[1] || t.below(limbs.forearm[0], c) ||
                       t.below(limbs.forearm[1], c);
      if (!t.end_site(c) && !arm && (branch < 0 || t.reach(c) > t.reach(branch))) branch = c;
    }
    if (branch >= 0) {
      std::vector<int> chain = t.longest_chain(branch);
      while (t.end_site(chain.back())) chain.pop_back();
      head = chain.back();
    }
    head_how = MappedBy::kStructure;
  }
  if (head >= 0) r.head = {head, head_how};
  // Neck: of the joints between chest and head, the one whose distance from the chest along the
  // bones, as a fraction of chest → head, is nearest the profile's (Neck and Neck1 of CMU's
  // cgspeed files: Neck sits on the chest, Neck1 halfway up). None between them: virtual.
  if (chest >= 0 && head >= 0 && t.below(head, chest)) {
    const double whole = path_length(t, chest, head);
    int neck = -1;
    double best = 0;
    for (int j = t.parent(head); j != chest; j = t.parent(j)) {
      const double off = std::abs((whole > 0 ? path_length(t, chest, j) / whole : 0) - neck_fraction);
      if (neck < 0 || off <= best) neck = j, best = off;
    }
    r.neck = neck >= 0 ? tag(neck, "neck", MappedBy::kStructure) : Found{-1, MappedBy::kVirtual};
  } else if (head >= 0 && chest < 0) {
    r.neck = tag(find_alias(t, Side::kNone, A("neck"), [&](int j) { return t.below(head, j); }), "neck", MappedBy::kAlias);
  }
  // Upper arm between chest and forearm (by alias, else the structure's, else the forearm's
  // parent); collar above it. A "shoulder" (Rigify's shoulder.R, Mixamo's RightShoulder) with
  // joints between it and the forearm and no collar or clavicle above it is the collar.
  auto named_collar_above = [&](int s, int j) {
    for (int a = t.parent(j); a >= 0 && a != chest; a = t.parent(a))
      if (t.words(a).side == sides[s] && (t.words(a).base == "collar" || t.words(a).base == "clavicle")) return true;
    return false;
  };
  for (int s = 0; s < 2; ++s) {
    const int fa = limbs.forearm[s];
    int sh = find_alias(t, sides[s], A("shldr"), [&](int j) { return t.below(j, chest) && t.below(fa, j); });
    MappedBy sh_how = MappedBy::kAlias;
    if (sh < 0 && limbs.shldr[s] >= 0 && t.below(limbs.shldr[s], chest)) sh = limbs.shldr[s], sh_how = MappedBy::kStructure;
    if (sh < 0 && fa >= 0 && t.below(t.parent(fa), chest)) sh = t.parent(fa), sh_how = MappedBy::kStructure;
    if (sh >= 0 && t.words(sh).base == "shoulder" && t.below(fa, sh) && t.child_toward(sh, fa) != fa &&
        !named_collar_above(s, sh))
      sh = t.child_toward(sh, fa), sh_how = MappedBy::kStructure;
    if (sh >= 0) r.shldr[s] = {sh, sh_how};
    const int collar = t.child_toward(chest, sh);
    if (collar >= 0 && collar != sh) r.collar[s] = tag(collar, "collar", MappedBy::kStructure);
    else if (sh >= 0) r.collar[s] = {-1, MappedBy::kVirtual};
  }
  // Hip: where the legs and the spine meet; without legs or spine (a partial rig) by name, above
  // the chest when there is one.
  int hip = t.lca(t.lca(limbs.thigh[0], limbs.thigh[1]), chest);
  if (hip >= 0) {
    r.hip = tag(hip, "hip", MappedBy::kStructure);
  } else {
    hip = find_alias(t, Side::kNone, A("hip"), [&](int j) { return chest < 0 || t.below(chest, j); });
    if (hip >= 0) r.hip = {hip, MappedBy::kAlias};
  }
  // Buttocks between the hip and the thighs; toe tips at the end of the longest chain below each
  // foot. A buttock, collar or neck of zero length is still the file's joint: the model's own
  // collars and buttocks are joints too, and retargeting places a joint that sits on its parent
  // from its neighbours (retarget.hpp to_model).
  for (int s = 0; s < 2; ++s) {
    const int th = limbs.thigh[s];
    const int b = t.child_toward(hip, th);
    if (b >= 0 && b != th) r.buttock[s] = tag(b, "buttock", MappedBy::kStructure);
    else if (th >= 0) r.buttock[s] = {-1, MappedBy::kVirtual};
    const int ft = limbs.foot[s];
    if (ft >= 0 && !t.children(ft).empty()) r.footend[s] = {t.longest_chain(ft).back(), MappedBy::kStructure};
  }
  // One pelvis joint that holds both thighs is no buttock of either side: both are virtual.
  if (r.buttock[0].joint >= 0 && r.buttock[0].joint == r.buttock[1].joint) r.buttock[0] = r.buttock[1] = {-1, MappedBy::kVirtual};
  return r;
}

// Where the profile's neck sits between its chest and head along the bones (0 = on the chest,
// 1 = on the head), from its rest offsets; a profile of names only (rest offsets 0) has the
// model's: standard.bvh's chest → neck 22.30 cm, neck → head 7.18 cm.
constexpr double kStandardNeckFraction = 22.30 / (22.30 + 7.18);
double neck_fraction(const JointProfile& p) {
  for (int k = 1; k < p.joint_count(); ++k) {
    if (joint_words(p.joint_names[k]).base != "neck") continue;
    for (int c = 0; c < p.joint_count(); ++c) {
      if (p.parents[c] != k || joint_words(p.joint_names[c]).base != "head") continue;
      const double down = p.rest_offsets_cm.row(k).norm(), up = p.rest_offsets_cm.row(c).norm();
      if (down + up > 0) return down / (down + up);
    }
  }
  return kStandardNeckFraction;
}

// Nearest profile ancestor of k that is mapped to a file joint.
int mapped_ancestor(const JointProfile& p, const RigMapping& m, int k) {
  for (int a = p.parents[k]; a >= 0; a = p.parents[a])
    if (m.skeleton_joint[a] >= 0) return a;
  return -1;
}

}  // namespace

RigMapping map_rig(const Clip& clip, const JointProfile& profile, const JointAliases& aliases, const UserMapping* user) {
  const Skeleton& s = clip.skeleton;
  const int J = profile.joint_count();
  RigMapping m;
  m.skeleton_joint.assign(J, -1);
  m.how.assign(J, MappedBy::kMissing);
  // The model's own rig: every joint under its own name.
  bool all_named = true;
  for (int k = 0; k < J; ++k) {
    const int j = s.find(profile.joint_names[k]);
    if (j < 0) all_named = false;
    m.skeleton_joint[k] = j;
  }
  if (all_named) {
    std::fill(m.how.begin(), m.how.end(), MappedBy::kName);
  } else {
    const Tree t(s);
    const Roles roles = find_roles(t, clip, aliases, neck_fraction(profile));
    for (int k = 0; k < J; ++k) {
      const Found* f = roles.role(joint_words(profile.joint_names[k]));
      // A profile joint no rule knows (another profile) is found by its own name only.
      const int j = f ? f->joint : s.find(profile.joint_names[k]);
      m.skeleton_joint[k] = j;
      m.how[k] = f ? f->how : (j >= 0 ? MappedBy::kName : MappedBy::kMissing);
      if (m.how[k] == MappedBy::kAlias && s.joints[j].name == profile.joint_names[k]) m.how[k] = MappedBy::kName;
    }
  }
  if (user) {
    for (const auto& [pj, fj] : user->joints) {
      const auto it = std::find(profile.joint_names.begin(), profile.joint_names.end(), pj);
      if (it == profile.joint_names.end()) {
        m.problems.push_back(user->source + ": " + pj + " is not a joint of profile " + profile.name);
        continue;
      }
      const int k = static_cast<int>(it - profile.joint_names.begin());
      if (fj.empty()) {
        if (!may_be_virtual(profile, k)) {
          m.problems.push_back(user->source + ": " + pj + " cannot be null (only collars, buttocks and neck can)");
          continue;
        }
        m.skeleton_joint[k] = -1;
        m.how[k] = MappedBy::kVirtual;
        continue;
      }
      const int j = s.find(fj);
      if (j < 0) {
        m.problems.push_back(user->source + ": " + pj + " → " + fj + ": no joint " + fj + " in " + clip.source);
        continue;
      }
      m.skeleton_joint[k] = j;
      m.how[k] = MappedBy::kUser;
    }
  }
  // What keeps the model from using it.
  std::string missing;
  for (int k = 0; k < J; ++k) {
    if (m.how[k] == MappedBy::kVirtual && !may_be_virtual(profile, k)) m.how[k] = MappedBy::kMissing;
    if (m.how[k] == MappedBy::kMissing) missing += (missing.empty() ? "" : ", ") + profile.joint_names[k];
  }
  if (!missing.empty()) m.problems.push_back("no joint for " + missing);
  for (int k = 0; k < J; ++k) {
    const int j = m.skeleton_joint[k];
    if (j < 0) continue;
    for (int other = 0; other < k; ++other)
      if (m.skeleton_joint[other] == j)
        m.problems.push_back(profile.joint_names[k] + " and " + profile.joint_names[other] + " are both " + s.joints[j].name);
    const int a = mapped_ancestor(profile, m, k);
    if (k > 0 && a < 0) {
      m.problems.push_back(profile.joint_names[k] + " (" + s.joints[j].name + ") has no mapped joint above it");
      continue;
    }
    if (a < 0) continue;
    const int ja = m.skeleton_joint[a];
    bool below = false;
    for (int up = s.joints[j].parent; up >= 0 && !below; up = s.joints[up].parent) below = up == ja;
    if (!below)
      m.problems.push_back(profile.joint_names[k] + " (" + s.joints[j].name + ") is not below " + profile.joint_names[a] +
                           " (" + s.joints[ja].name + ")");
  }
  for (int k = 0; k < J; ++k)
    if (m.how[k] == MappedBy::kVirtual) {
      bool child_mapped = false;
      for (int c = 0; c < J; ++c)
        if (profile.parents[c] == k && m.skeleton_joint[c] >= 0) child_mapped = true;
      if (mapped_ancestor(profile, m, k) < 0 || !child_mapped)
        m.problems.push_back(profile.joint_names[k] + " cannot be placed: the joints around it are not mapped");
    }
  check_limb_proportions(clip, profile, m);
  return m;
}

std::string mapping_error(const RigMapping& m, const JointProfile& profile, const std::string& source) {
  std::string out = "skeleton of " + source + " does not fit profile " + profile.name + ": ";
  for (size_t i = 0; i < m.problems.size(); ++i) out += (i ? "; " : "") + m.problems[i];
  return out;
}

std::string format_user_mapping(const RigMapping& m, const Skeleton& s, const JointProfile& profile) {
  Json joints = Json::object();
  for (int k = 0; k < profile.joint_count(); ++k) {
    if (m.how[k] == MappedBy::kMissing) continue;
    const int j = m.skeleton_joint[k];
    joints.set(profile.joint_names[k], j >= 0 ? Json(s.joints[j].name) : Json());
  }
  Json doc = Json::object();
  doc.set("profile", profile.name);
  doc.set("joints", std::move(joints));
  return write_json_pretty(doc) + "\n";
}

}  // namespace inbetween
