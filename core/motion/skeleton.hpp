// A joint hierarchy and a clip of channel values, as read from BVH (no kinematics here).
// Joints are stored parent-before-child so forward kinematics is one linear loop.
// Not for: joint selection (profile.hpp) or positions (kinematics.hpp).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <string>
#include <vector>

namespace inbetween {

enum class Channel : unsigned char { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct Joint {
  std::string name;            // as in the file ("hip", "mixamorig:Hips"); End Sites: parent + "_end"
  int parent = -1;             // index into Skeleton::joints, -1 for a root; always < own index
  Eigen::Vector3d offset_cm = Eigen::Vector3d::Zero();  // OFFSET: rest translation from parent
  std::vector<Channel> channels;  // in file order; rotation order = order of rotation channels
  bool end_site = false;          // true for an "End Site" (no channels, no children)
  int first_channel = 0;          // column of channels[0] in Clip::channels
  // Position channels are the joint's local translation and replace OFFSET (BVH's convention,
  // Blender's and MotionBuilder's reading). True when the reader found a non-root joint whose
  // position channels stay 0 in every frame while its OFFSET does not (MakeHuman writes them so):
  // then they are read as additions to OFFSET, else every bone of the file would collapse.
  bool position_channels_add = false;
};

struct Skeleton {
  std::vector<Joint> joints;  // parent-before-child
  int channel_count() const {
    int n = 0;
    for (const auto& j : joints) n += static_cast<int>(j.channels.size());
    return n;
  }
  // Index of the joint with this name, or -1.
  int find(const std::string& name) const {
    for (size_t i = 0; i < joints.size(); ++i)
      if (joints[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

// Channel values per frame: rows are frames, columns follow Joint::first_channel.
// Positions in centimetres, rotations in degrees (BVH units).
using ChannelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Clip {
  std::string source;      // file path or a label, used in messages
  Skeleton skeleton;
  double frame_time_s = 1.0 / 120.0;  // "Frame Time"
  ChannelMatrix channels;  // (frames, skeleton.channel_count())
  int frame_count() const { return static_cast<int>(channels.rows()); }
  double fps() const { return 1.0 / frame_time_s; }
};

}  // namespace inbetween
