// `inbetween info FILE.bvh... [--json] [--positions OUT.csv]`: what a BVH file holds (joints,
// channels, rotation orders, frames, rate, warnings), a guess of its units and up axis, and how
// it maps onto the model's profile; --positions writes FK of every joint for every frame.
#include <cstdio>
#include <map>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/clip_export.hpp"
#include "core/io/json.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween info FILE.bvh... [--json] [--positions OUT.csv] [--model M.safetensors]\n"
    "                      [--mapping M.json] [--units U] [--up A]\n\n"
    "Describes each file: joints (End Sites included) with their channels and rotation orders,\n"
    "frames, frame time, fps and duration, the reader's warnings, a guess of the length unit (from\n"
    "the body's height along its bones) and of the up axis (from head − hip over the motion), and\n"
    "the mapping onto the model's joint profile (cmu-aclstm-22): which file joint is each profile\n"
    "joint and how it was found (name, alias, structure, user, virtual), what is missing, and\n"
    "what looks odd (a limb bone of unusual length for the body's height, left and right of\n"
    "different lengths: a warning, or a problem when clearly wrong).\n"
    "--json prints one JSON array (one object per file) instead of text.\n"
    "--positions OUT.csv (one file only) writes forward kinematics of every joint, End Sites\n"
    "included, for every frame, in the file's own units and axes: a header\n"
    "`frame,<joint>_x,<joint>_y,<joint>_z,...` then one row per frame (0-based).";

std::string rotation_order(const Joint& j) {
  std::string order;
  for (Channel c : j.channels)
    if (c == Channel::Xrotation) order += 'X';
    else if (c == Channel::Yrotation) order += 'Y';
    else if (c == Channel::Zrotation) order += 'Z';
  return order;
}

const char* channel_name(Channel c) {
  static const char* kNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return kNames[static_cast<int>(c)];
}

Json describe(const std::string& path, const RigInput& in, const JointProfile& profile) {
  const Clip& c = in.clip;
  Json j = Json::object();
  j.set("file", path);
  int joints = 0, end_sites = 0;
  std::map<std::string, int> orders;
  Json list = Json::array();
  for (const Joint& jt : c.skeleton.joints) {
    (jt.end_site ? end_sites : joints) += 1;
    Json o = Json::object();
    o.set("name", jt.name);
    o.set("parent", jt.parent >= 0 ? Json(c.skeleton.joints[jt.parent].name) : Json());
    o.set("end_site", jt.end_site);
    o.set("offset", Json(Json::Array{jt.offset_cm.x(), jt.offset_cm.y(), jt.offset_cm.z()}));
    Json ch = Json::array();
    for (Channel x : jt.channels) ch.push_back(channel_name(x));
    o.set("channels", std::move(ch));
    if (!rotation_order(jt).empty()) {
      o.set("rotation_order", rotation_order(jt));
      orders[rotation_order(jt)] += 1;
    }
    list.push_back(std::move(o));
  }
  j.set("joint_count", joints);
  j.set("end_site_count", end_sites);
  j.set("channel_count", c.skeleton.channel_count());
  j.set("frames", c.frame_count());
  j.set("frame_time_s", c.frame_time_s);
  j.set("fps", c.fps());
  j.set("duration_s", c.frame_count() * c.frame_time_s);
  Json ord = Json::object();
  for (const auto& [o, n] : orders) ord.set(o, n);
  j.set("rotation_orders", std::move(ord));
  Json warnings = Json::array();
  for (const auto& w : in.warnings) warnings.push_back(w);
  j.set("warnings", std::move(warnings));
  Json units = Json::object();
  units.set("unit", in.space.unit.name);
  units.set("guessed", in.space.unit_guessed);
  units.set("height", in.space.height);
  units.set("height_cm", in.space.height * in.space.unit.cm);
  j.set("units", std::move(units));
  Json up = Json::object();
  up.set("axis", in.space.up.name());
  up.set("guessed", in.space.up_guessed);
  j.set("up", std::move(up));
  Json mapping = Json::object();
  mapping.set("profile", profile.name);
  mapping.set("usable", in.mapping.usable());
  Json joints_map = Json::array();
  Json missing = Json::array();
  for (int k = 0; k < profile.joint_count(); ++k) {
    Json m = Json::object();
    m.set("profile_joint", profile.joint_names[k]);
    const int s = in.mapping.skeleton_joint[k];
    m.set("file_joint", s >= 0 ? Json(c.skeleton.joints[s].name) : Json());
    m.set("by", mapped_by_name(in.mapping.how[k]));
    if (in.mapping.how[k] == MappedBy::kMissing) missing.push_back(profile.joint_names[k]);
    joints_map.push_back(std::move(m));
  }
  mapping.set("joints", std::move(joints_map));
  mapping.set("missing", std::move(missing));
  Json problems = Json::array();
  for (const auto& p : in.mapping.problems) problems.push_back(p);
  mapping.set("problems", std::move(problems));
  Json mapping_warnings = Json::array();
  for (const auto& w : in.mapping.warnings) mapping_warnings.push_back(w);
  mapping.set("warnings", std::move(mapping_warnings));
  j.set("mapping", std::move(mapping));
  j.set("joints", std::move(list));
  return j;
}

void print_text(const Json& j) {
  auto num = [&](const char* k) { return j.find(k)->as_number(); };
  std::printf("%s\n", j.find("file")->as_string().c_str());
  std::printf("  %d joints + %d End Sites, %d channels; %d frames, frame time %.6g s (%.3f fps), %.2f s\n",
              static_cast<int>(num("joint_count")), static_cast<int>(num("end_site_count")),
              static_cast<int>(num("channel_count")), static_cast<int>(num("frames")), num("frame_time_s"), num("fps"),
              num("duration_s"));
  std::string orders;
  for (const auto& [o, n] : j.find("rotation_orders")->as_object())
    orders += (orders.empty() ? "" : ", ") + o + " (" + std::to_string(static_cast<int>(n.as_number())) + " joints)";
  std::printf("  rotation orders: %s\n", orders.empty() ? "none" : orders.c_str());
  const Json& u = *j.find("units");
  std::printf("  units: %s (%s; body height along the bones %.4g %s = %.0f cm)\n", u.find("unit")->as_string().c_str(),
              u.find("guessed")->as_bool() ? "guessed" : "given", u.find("height")->as_number(),
              u.find("unit")->as_string().c_str(), u.find("height_cm")->as_number());
  const Json& up = *j.find("up");
  std::printf("  up axis: %s (%s)\n", up.find("axis")->as_string().c_str(), up.find("guessed")->as_bool() ? "guessed" : "given");
  for (const Json& w : j.find("warnings")->as_array()) std::printf("  warning: %s\n", w.as_string().c_str());
  std::printf("  joints:\n");
  for (const Json& jt : j.find("joints")->as_array()) {
    std::string ch;
    for (const Json& c : jt.find("channels")->as_array()) ch += " " + c.as_string();
    const Json* parent = jt.find("parent");
    std::printf("    %-24s %s%s%s\n", jt.find("name")->as_string().c_str(),
                parent->is_null() ? "(root)" : ("< " + parent->as_string()).c_str(), jt.find("end_site")->as_bool() ? " End Site" : "",
                ch.c_str());
  }
  const Json& m = *j.find("mapping");
  std::printf("  mapping onto %s: %s\n", m.find("profile")->as_string().c_str(),
              m.find("usable")->as_bool() ? "usable" : "NOT usable by the model (INTER and HERMITE still run)");
  for (const Json& e : m.find("joints")->as_array()) {
    const Json* fj = e.find("file_joint");
    std::printf("    %-10s <- %-24s (%s)\n", e.find("profile_joint")->as_string().c_str(),
                fj->is_null() ? "-" : fj->as_string().c_str(), e.find("by")->as_string().c_str());
  }
  std::string missing;
  for (const Json& x : m.find("missing")->as_array()) missing += (missing.empty() ? "" : ", ") + x.as_string();
  std::printf("  missing: %s\n", missing.empty() ? "none" : missing.c_str());
  for (const Json& w : m.find("warnings")->as_array()) std::printf("  mapping warning: %s\n", w.as_string().c_str());
  for (const Json& p : m.find("problems")->as_array()) std::printf("  problem: %s\n", p.as_string().c_str());
}

}  // namespace

int cmd_info(const Argv& argv) {
  FlagSet set("inbetween info", kHelp);
  std::string positions, model_path;
  bool json = false;
  std::vector<std::string> inputs;
  set.toggle("--json", json, "print a JSON array, one object per file");
  set.text("--positions", positions, "OUT.csv", "write FK of every joint for every frame (one input file)");
  set.text("--model", model_path, "M.safetensors", "map onto this model's profile (default: cmu-aclstm-22)");
  const RigFlags rig_flags(set);
  set.positionals("BVH", inputs, ".bvh files");
  if (auto exit = parse_flags(set, argv, "info")) return *exit;
  if (inputs.empty()) return usage_error("info", "no input: give one or more .bvh files");
  if (!positions.empty() && inputs.size() != 1)
    return usage_error("info", "flag --positions: give exactly one .bvh file (got " + std::to_string(inputs.size()) + ")");
  JointProfile profile = cmu_aclstm_22_names();
  if (!model_path.empty()) {
    auto model = load_model(model_path);
    if (!model) return fail("info", model.message());
    profile = model->info.profile;
  }
  Json all = Json::array();
  for (const std::string& path : inputs) {
    auto in = read_rig_input(path, profile, rig_flags);
    if (!in) return fail("info", in.message());
    const Json j = describe(path, *in, profile);
    if (json) all.push_back(j);
    else print_text(j);
    if (!positions.empty()) {
      if (auto s = write_text_file_atomic(positions, joint_positions_csv(in->clip.skeleton, in->positions, 0)); !s)
        return fail("info", s.message());
      std::fprintf(stderr, "wrote %s: %d frames × %zu joints\n", positions.c_str(), in->clip.frame_count(),
                   in->clip.skeleton.joints.size());
    }
  }
  if (json) std::printf("%s\n", write_json(all).c_str());
  return 0;
}

}  // namespace inbetween::cli
