#pragma once
// Basic geometric types shared by every module.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>

namespace sf {

using Vec3 = Eigen::Vector3f;   // a point in mm (12 bytes, no alignment needs)
using Vec3d = Eigen::Vector3d;
using Vec2 = Eigen::Vector2f;
using Mat4d = Eigen::Matrix4d;
using Triangle = std::array<int32_t, 3>;

// The six body parts; the numbers are the on-disk values (DESIGN.md, .parts files).
// Left and right are the SUBJECT's own left and right.
enum class Part : uint8_t { Head = 0, Torso = 1, LeftArm = 2, RightArm = 3, LeftLeg = 4, RightLeg = 5 };
constexpr int kPartCount = 6;
constexpr std::array<const char*, kPartCount> kPartNames = {
    "head", "torso", "left_arm", "right_arm", "left_leg", "right_leg"};
inline const char* partName(Part p) { return kPartNames[static_cast<int>(p)]; }

// The body frame (every step after align works in it): millimetres, Z up,
// floor at z = 0, the subject faces -Y, +X is the subject's own left. It is the
// same convention as the ground truth's canonical frame.

}  // namespace sf
