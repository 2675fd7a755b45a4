// Synthetic humanoid and motion (see synthetic.hpp). Proportions are round numbers of our own.
#include "core/motion/synthetic.hpp"

#include <cmath>

namespace inbetween {

namespace {

constexpr Channel kRootChannels[] = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                     Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
constexpr Channel kJointChannels[] = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};

void add(Skeleton& s, const char* name, int parent, double x, double y, double z, bool end_site = false) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.offset_cm = {x, y, z};
  j.end_site = end_site;
  if (!end_site) {
    if (parent < 0)
      j.channels.assign(std::begin(kRootChannels), std::end(kRootChannels));
    else
      j.channels.assign(std::begin(kJointChannels), std::end(kJointChannels));
  }
  j.first_channel = s.channel_count();
  s.joints.push_back(j);
}

}  // namespace

Skeleton synthetic_skeleton() {
  Skeleton s;
  add(s, "hip", -1, 0, 0, 0);            // 0
  add(s, "abdomen", 0, 0, 20, 0);        // 1
  add(s, "chest", 1, 0, 12, 0);          // 2
  add(s, "neck", 2, 0, 22, -2);          // 3
  add(s, "head", 3, 0, 8, 1);            // 4
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? -1 : 1;
    const int first = static_cast<int>(s.joints.size());
    add(s, side == 0 ? "rCollar" : "lCollar", 2, sx * 3, 19, -4);
    add(s, side == 0 ? "rShldr" : "lShldr", first, sx * 9, -2, 1);
    add(s, side == 0 ? "rForeArm" : "lForeArm", first + 1, sx * 28, 0, 0);
    add(s, side == 0 ? "rHand" : "lHand", first + 2, sx * 23, 0, 3);
  }
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? -1 : 1;
    const int first = static_cast<int>(s.joints.size());
    add(s, side == 0 ? "rButtock" : "lButtock", 0, sx * 9, 4, 1);
    add(s, side == 0 ? "rThigh" : "lThigh", first, 0, -2, -2);
    add(s, side == 0 ? "rShin" : "lShin", first + 1, 0, -37, 1);
    add(s, side == 0 ? "rFoot" : "lFoot", first + 2, sx * 0.5, -45, -5);
    add(s, side == 0 ? "rFoot_end" : "lFoot_end", first + 3, 0, -4, 12, true);
  }
  return s;
}

Clip synthetic_clip(int frames, double fps) {
  Clip c;
  c.source = "synthetic";
  c.skeleton = synthetic_skeleton();
  c.frame_time_s = 1.0 / fps;
  c.channels.setZero(frames, c.skeleton.channel_count());
  const double kPi = 3.14159265358979323846;
  for (int t = 0; t < frames; ++t) {
    const double time_s = t / fps, phase = 2 * kPi * 0.8 * time_s;  // 0.8 strides per second
    double* row = c.channels.row(t).data();
    auto set_rot = [&](const char* name, double z, double x, double y) {
      const Joint& j = c.skeleton.joints[c.skeleton.find(name)];
      row[j.first_channel] = z;
      row[j.first_channel + 1] = x;
      row[j.first_channel + 2] = y;
    };
    row[0] = 10 * std::sin(0.3 * phase);                    // Xposition: sway
    row[1] = 90 + 2 * std::cos(2 * phase);                   // Yposition: bob
    row[2] = 60 * time_s;                                    // Zposition: 60 cm/s forward
    set_rot("abdomen", 0, 5 * std::sin(phase), 8 * std::sin(phase));
    set_rot("rShldr", -70 + 10 * std::sin(phase), 30 * std::sin(phase), 0);
    set_rot("lShldr", 70 - 10 * std::sin(phase), -30 * std::sin(phase), 0);
    set_rot("rForeArm", 0, 0, -20 - 15 * std::sin(phase));
    set_rot("lForeArm", 0, 0, 20 + 15 * std::sin(phase));
    set_rot("rThigh", 0, -30 * std::sin(phase), 0);
    set_rot("lThigh", 0, 30 * std::sin(phase), 0);
    set_rot("rShin", 0, 25 * (1 - std::cos(phase)), 0);
    set_rot("lShin", 0, 25 * (1 + std::cos(phase)), 0);
    set_rot("head", 0, 0, 15 * std::sin(0.5 * phase));
  }
  return c;
}

}  // namespace inbetween
