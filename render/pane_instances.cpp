// append_pane_instances, static_content_key (see pane_instances.hpp).
#include "render/pane_instances.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace inbetween::render {

namespace {

class ContentHash {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void add(const T& v) { bytes(&v, sizeof v); }
  template <typename T>
  void add_vector(const std::vector<T>& v) {
    add(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 14695981039346656037ull;
};

// True when the opaque poses `a` and `b` (runs of `instances`) have the same joints and bones
// to within 1e-3 cm and cast the same shadow: drawn after `a`, `b` fails the depth test
// everywhere, and the shadow map keeps the larger of the two. In a one-pane overlay every
// method's x_1 and x_f are the same pose.
bool same_geometry(const std::vector<float>& instances, const InstanceScratch::PoseRun& a,
                   const InstanceScratch::PoseRun& b) {
  if (a.count != b.count) return false;
  constexpr float kSameCm = 1e-3f;
  for (int i = 0; i < a.count; ++i) {
    const float* p = &instances[static_cast<std::size_t>(a.first + i) * kFloatsPerInstance];
    const float* q = &instances[static_cast<std::size_t>(b.first + i) * kFloatsPerInstance];
    for (int k = 0; k < 8; ++k)
      if (std::abs(p[k] - q[k]) > kSameCm) return false;
    if (p[13] != q[13]) return false;  // shadow weight
  }
  return true;
}

}  // namespace

InstanceCounts append_pane_instances(const Scene& scene, SkeletonParts parts, std::vector<float>& out,
                                     InstanceScratch& scratch) {
  const glm::vec3 eye = scene.camera.eye_cm(), forward = scene.camera.forward();
  std::vector<float>& instances = scratch.unsorted;
  instances.clear();
  scratch.runs.clear();
  scratch.ghost_runs.clear();
  scratch.ghost_bone_ids.clear();
  int next_bone_id = 0;  // ids of the current skeleton's bones start here
  const std::vector<SkeletonDraw>* lists[2] = {parts != SkeletonParts::kLive ? &scene.skeletons : nullptr,
                                               parts != SkeletonParts::kStatic ? &scene.live : nullptr};
  for (const std::vector<SkeletonDraw>* list : lists) {
    if (!list) continue;
    for (const SkeletonDraw& s : *list) {
      const int joints = static_cast<int>(s.parents.size());
      if (joints == 0 || s.poses.cols() != 3 * joints) continue;  // malformed: nothing to draw
      bool has_bones = false;
      for (int p : s.parents) has_bones = has_bones || (p >= 0 && p < joints);
      for (Eigen::Index row = 0; row < s.poses.rows(); ++row) {
        const auto r = static_cast<std::size_t>(row);
        const float opacity = s.colour.a * (r < s.pose_opacity.size() ? s.pose_opacity[r] : 1.0f);
        if (opacity <= kMinOpacity) continue;
        const bool opaque = opacity >= kOpaque;
        const float highlight = r < s.pose_highlight.size() && s.pose_highlight[r] ? 1.0f : 0.0f;
        const float* p = s.poses.row(row).data();
        InstanceScratch::PoseRun run;
        run.first = static_cast<int>(instances.size() / kFloatsPerInstance);
        run.opacity = opacity;
        run.first_bone_id = next_bone_id;
        auto push = [&](const float* a, const float* b, float radius) {
          instances.insert(instances.end(), {a[0], a[1], a[2], radius, b[0], b[1], b[2], 0.0f, s.colour.r, s.colour.g,
                                             s.colour.b, opacity, highlight, s.shadow * opacity, 0.0f, 0.0f});
        };
        const float ghost_radius = 0.5f * (s.joint_radius_cm + s.bone_radius_cm);
        for (int j = 0; j < joints; ++j)
          if (const int parent = s.parents[static_cast<std::size_t>(j)]; parent >= 0 && parent < joints)
            push(p + 3 * parent, p + 3 * j, opaque ? s.bone_radius_cm : ghost_radius);
        if (opaque || !has_bones)
          for (int j = 0; j < joints; ++j) push(p + 3 * j, p + 3 * j, s.joint_radius_cm);
        glm::vec3 centroid(0);
        for (int j = 0; j < joints; ++j) centroid += glm::vec3(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
        run.count = static_cast<int>(instances.size() / kFloatsPerInstance) - run.first;
        run.view_depth = glm::dot(centroid / static_cast<float>(joints) - eye, forward);
        (opaque ? scratch.runs : scratch.ghost_runs).push_back(run);
      }
      next_bone_id += joints;  // at most one bone per joint
    }
  }
  scratch.bone_id_count = next_bone_id;
  auto copy_run = [&](const InstanceScratch::PoseRun& run) {
    const auto begin = instances.begin() + static_cast<std::ptrdiff_t>(run.first) * kFloatsPerInstance;
    out.insert(out.end(), begin, begin + static_cast<std::ptrdiff_t>(run.count) * kFloatsPerInstance);
  };
  InstanceCounts counts;
  for (std::size_t r = 0; r < scratch.runs.size(); ++r) {
    bool repeated = false;
    for (std::size_t e = 0; e < r && !repeated; ++e) repeated = same_geometry(instances, scratch.runs[e], scratch.runs[r]);
    if (repeated) continue;  // hidden behind its twin by the depth test, and casts the same shadow
    copy_run(scratch.runs[r]);
    counts.opaque += scratch.runs[r].count;
  }
  std::stable_sort(scratch.ghost_runs.begin(), scratch.ghost_runs.end(),
                   [](const auto& a, const auto& b) { return a.view_depth > b.view_depth; });
  for (const auto& run : scratch.ghost_runs) {
    copy_run(run);
    counts.ghosts += run.count;
    for (int k = 0; k < run.count; ++k) scratch.ghost_bone_ids.push_back(run.first_bone_id + k);
  }
  return counts;
}

namespace {

void add_backdrop(ContentHash& h, const Scene& scene) {
  h.add(scene.viewport.width);
  h.add(scene.viewport.height);
  h.add(scene.camera.view());
  h.add(scene.camera.projection(scene.viewport.aspect()));
  h.add(scene.camera.fov_y_deg), h.add(scene.camera.distance_cm), h.add(scene.camera.target_cm);
  const GroundStyle& g = scene.ground;
  h.add(g.visible), h.add(g.height_cm), h.add(g.cell_cm), h.add(g.fade_radius_cm), h.add(g.colour);
  h.add(g.line_colour), h.add(g.shadow_strength), h.add(g.shadow_blur_cm);
  h.add(scene.background_top), h.add(scene.background_bottom);
}

}  // namespace

std::uint64_t static_content_key(const Scene& scene) {
  ContentHash h;
  add_backdrop(h, scene);
  h.add(scene.ghost_resolution), h.add(scene.ghost_layer_min_bones), h.add(scene.ghost_merge_px);
  h.add(scene.skeletons.size());
  for (const SkeletonDraw& d : scene.skeletons) {
    h.add(d.poses.rows()), h.add(d.poses.cols());
    h.bytes(d.poses.data(), static_cast<std::size_t>(d.poses.size()) * sizeof(float));
    h.add_vector(d.parents), h.add_vector(d.pose_opacity), h.add_vector(d.pose_highlight);
    h.add(d.colour), h.add(d.joint_radius_cm), h.add(d.bone_radius_cm), h.add(d.shadow);
  }
  return h.value();
}

std::uint64_t backdrop_key(const Scene& scene) {
  ContentHash h;
  add_backdrop(h, scene);
  return h.value();
}

}  // namespace inbetween::render
