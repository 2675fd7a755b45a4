// append_pane_instances: a pane's opaque pose that repeats an earlier one (every method's x_1 and
// x_f in a one-pane overlay) is left out, and the picture is the same as with it drawn.
#include <gtest/gtest.h>

#include "render/pane_instances.hpp"
#include "render_fixtures.hpp"

namespace inbetween::render {
namespace {

SkeletonDraw pose(const glm::vec4& colour, float x_cm) {
  SkeletonDraw d;
  d.poses = test::figure_pose(x_cm, 0);
  d.parents = test::figure_parents();
  d.colour = colour;
  return d;
}

Scene scene_with(const std::vector<SkeletonDraw>& skeletons) {
  Scene s;
  s.viewport = {0, 0, 160, 120};
  s.camera.target_cm = {0, 90, 0};
  s.camera.distance_cm = 400;
  s.skeletons = skeletons;
  return s;
}

int opaque_instances(const Scene& s) {
  std::vector<float> out;
  InstanceScratch scratch;
  return append_pane_instances(s, SkeletonParts::kAll, out, scratch).opaque;
}

TEST(PaneInstances, ARepeatedOpaquePoseIsLeftOutAndChangesNothing) {
  const glm::vec4 red{0.9f, 0.1f, 0.1f, 1}, blue{0.1f, 0.1f, 0.9f, 1};
  const Scene one = scene_with({pose(red, 0)});
  const Scene twice = scene_with({pose(red, 0), pose(blue, 0)});
  const Scene apart = scene_with({pose(red, 0), pose(blue, 1.0f)});  // 1 cm to the side: another pose
  const int per_pose = opaque_instances(one);
  ASSERT_GT(per_pose, 0);
  EXPECT_EQ(opaque_instances(twice), per_pose);
  EXPECT_EQ(opaque_instances(apart), 2 * per_pose);
  Scene weaker_shadow = twice;
  weaker_shadow.skeletons[1].shadow = 0.5f;  // not the same shadow: kept
  EXPECT_EQ(opaque_instances(weaker_shadow), 2 * per_pose);

  auto rig = test::OffscreenRig::make(160, 120);
  ASSERT_TRUE(rig.ok());
  const Image a = rig.render({one}), b = rig.render({twice});
  EXPECT_EQ(test::fraction_differing(a, b, 0), 0.0);  // the red pose, pixel for pixel
}

}  // namespace
}  // namespace inbetween::render
