#pragma once
// The tracked state b (paper eq. 2): [rx ry rz tx ty tz, 9 animation units].
// Angles in degrees, translation in model units, animation values as Candide's
// own unit multipliers. Order is that of TRACK.csv (docs/CONTRACT.md).

#include <Eigen/Core>

#include <array>
#include <string_view>

namespace face {

inline constexpr int kPoseSize = 6;
inline constexpr int kAnimationSize = 9;
inline constexpr int kStateSize = kPoseSize + kAnimationSize;

using State = Eigen::Matrix<float, kStateSize, 1>;

enum StateIndex : int {
  kRx, kRy, kRz, kTx, kTy, kTz,
  kUpperLipRaiser, kJawDrop, kMouthStretch, kLipCornerDepressor,  // lower face
  kBrowLowerer, kOuterBrowRaiser, kEyesClosed, kYawLeftEyeball, kYawRightEyeball,  // upper face
};

// State indices of the lower-face (paper's parameters 1-4) and upper-face (5-9) units.
inline constexpr int kLowerFaceFirst = kUpperLipRaiser, kLowerFaceCount = 4;
inline constexpr int kUpperFaceFirst = kBrowLowerer, kUpperFaceCount = 5;

struct TrackedUnit {
  std::string_view csv_name;  // column name in TRACK.csv and key in INIT.json
  int unit_index;             // index into the .wfm animation units (file order)
};

inline constexpr std::array<TrackedUnit, kAnimationSize> kTrackedUnits{{
    {"upper_lip_raiser", 0},
    {"jaw_drop", 1},
    {"mouth_stretch", 2},
    {"lip_corner_depressor", 4},
    {"brow_lowerer", 3},
    {"outer_brow_raiser", 5},
    {"eyes_closed", 6},
    {"yaw_left_eyeball", 31},
    {"yaw_right_eyeball", 32},
}};

inline constexpr std::array<std::string_view, kPoseSize> kPoseNames{
    "pose_Rx", "pose_Ry", "pose_Rz", "pose_Tx", "pose_Ty", "pose_Tz"};

}  // namespace face
