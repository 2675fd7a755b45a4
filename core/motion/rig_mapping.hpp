// Mapping a rig from any exporter onto the model's joint profile: which joint of the file is
// which profile joint. Names first (the profile's own names, then aliases of the usual naming
// schemes, data in assets/profiles/<profile>.aliases.json; an End Site stands for a hand or foot
// no name gives), structural rules for the joints names cannot settle (chest, neck, collars,
// buttocks, toe tips), a structural fallback that finds each leg and arm chain the names did not
// find whole from the hierarchy, and a user mapping file over all of it; then a check of the
// limbs' proportions (rig_plausibility.hpp). Not for: units, axes or bone lengths (rig_space.hpp,
// retarget.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/motion/profile.hpp"
#include "core/result.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween {

// Aliases per profile base word ("shldr" for rShldr and lShldr), earlier ones preferred.
struct JointAliases {
  std::string profile;  // "cmu-aclstm-22"
  std::vector<std::pair<std::string, std::vector<std::string>>> by_base;
  const std::vector<std::string>* find(std::string_view base) const;
};

// Reads an aliases file: {"profile": name, "aliases": {base: [alias, ...], ...}}; aliases are
// lower-case letters only. Errors name the source and the field.
Result<JointAliases> parse_joint_aliases(std::string_view json_text, const std::string& source);
// assets/profiles/cmu-aclstm-22.aliases.json, embedded at build time.
const JointAliases& cmu_aclstm_22_aliases();

enum class MappedBy : unsigned char {
  kName,       // the file joint has the profile joint's own name (the model's rig)
  kAlias,      // an alias of assets/profiles/*.aliases.json
  kStructure,  // a structural rule (chest = where the arms branch, ...) or the structural fallback
  kUser,       // the user's mapping file
  kVirtual,    // no such joint in the file (no collar, no buttock, no neck): placed from its
               // neighbours on the model's rest offsets (retarget.hpp), never drawn or exported
  kMissing,    // not found: the rig cannot be used by the model
};
const char* mapped_by_name(MappedBy m);  // "name", "alias", "structure", "user", "virtual", "missing"

// The user's mapping file: {"profile": "cmu-aclstm-22", "joints": {"rShldr": "R_UpperArm", ...}};
// a joint given null is virtual (collars, buttocks, neck only). Joints not listed are found
// automatically.
struct UserMapping {
  std::string source;
  std::vector<std::pair<std::string, std::string>> joints;  // profile joint → file joint ("" = null)
};
Result<UserMapping> parse_user_mapping(std::string_view json_text, const std::string& source);
Result<UserMapping> read_user_mapping(const std::filesystem::path& path);

struct RigMapping {
  std::vector<int> skeleton_joint;    // (J) index into Skeleton::joints, -1 when virtual or missing
  std::vector<MappedBy> how;          // (J)
  std::vector<std::string> problems;  // each reason the model cannot use it; empty = usable
  // What looks odd but is used (rig_plausibility.hpp: a limb bone of unusual length for the
  // body's height, left and right of different lengths).
  std::vector<std::string> warnings;
  bool usable() const { return problems.empty(); }
  // True when every profile joint was found under its own name (the model's own rig).
  bool by_name() const;
  int count(MappedBy m) const;
};

// Maps `profile` onto the clip's skeleton (frame 0's pose decides left from right where names
// do not). `user` entries win over everything found automatically; unknown profile joints or
// file joints in it are problems that name the mapping file. Every mapping is then checked for
// limb proportions (rig_plausibility.hpp check_limb_proportions).
RigMapping map_rig(const Clip& clip, const JointProfile& profile, const JointAliases& aliases,
                   const UserMapping* user = nullptr);

// "skeleton of F.bvh does not fit profile cmu-aclstm-22: no joint for rHand, lHand; ..."
std::string mapping_error(const RigMapping& m, const JointProfile& profile, const std::string& source);

// The mapping as a user mapping file (JSON text, one joint per line), for saving and editing.
std::string format_user_mapping(const RigMapping& m, const Skeleton& s, const JointProfile& profile);

// Profile joints that may be virtual: a joint between two mapped ones that carries no motion of
// its own in the profile (collars, buttocks, neck).
bool may_be_virtual(const JointProfile& profile, int k);

}  // namespace inbetween
