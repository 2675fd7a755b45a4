// The studio's Export (see export.hpp).
#include "app/studio/state/export.hpp"

#include "core/clip_export.hpp"

namespace inbetween::studio {

std::string export_file_name(const StudioState& s, const ExportChoice& c) {
  const KeyState& k = s.keys();
  if (k.clip < 0) return "transition.bvh";
  return s.clips()[k.clip].path.stem().string() + "-" + method_key(c.method) + "-" + std::to_string(k.start) +
         "-" + std::to_string(k.end) + ".bvh";
}

std::string export_unavailable_reason(const StudioState& s) {
  const KeyState& k = s.keys();
  if (k.clip < 0 || k.clip >= static_cast<int>(s.clips().size()))
    return "Export writes motion on a clip's own skeleton: take the keys from a clip first (Load clip, then a start frame).";
  if (k.edited)
    return "Export needs the clip's own key frames: these keys were posed since they came from the clip "
           "(undo back to the clip's keys, or set the start frame again).";
  return "";
}

Result<std::string> export_transition(const StudioState& s, const ExportChoice& c, const std::filesystem::path& bvh) {
  const KeyState& k = s.keys();
  if (std::string why = export_unavailable_reason(s); !why.empty()) return Error{why};
  if (bvh.empty()) return Error{"Export: no file name given"};
  const ClipEntry& e = s.clips()[k.clip];
  const RigClip& rig = *e.rig;
  const bool learned = c.method == Method::kArtn || c.method == Method::kArtnPlus;
  std::optional<TransitionGenerator> generator;
  if (learned && rig.retarget) generator.emplace(*s.model());
  ClipTransitionOptions made;  // what the panes show: the studio's key-velocity setting
  made.key_velocity = s.key_velocity();
  made.clean_feet = s.clean_feet();
  auto t = clip_transition(rig.clip, rig.positions, rig.retarget ? &*rig.retarget : nullptr, generator ? &*generator : nullptr,
                           &s.model()->info, k.start, k.end, made);
  if (!t) return t.error();
  ExportOptions options;
  options.splice = c.splice;
  auto out = export_clip(rig, *t, c.method, options);
  if (!out) return out.error();
  std::filesystem::path csv;
  if (c.csv) csv = std::filesystem::path(bvh).replace_extension(".csv");
  if (Status st = write_clip_export(*out, bvh, csv); !st) return Error{st.message()};
  std::string summary = export_summary(*out, bvh);
  if (!csv.empty()) summary += "wrote " + csv.string() + ": joint positions of the transition's frames\n";
  return summary;
}

}  // namespace inbetween::studio
