#pragma once
// Lighting changes over a synthetic sequence, the hard case for a tracker that
// compares grey levels with those of its first frame. Each is optional and
// deterministic for the seed; together they multiply every pixel by
//   gain(f) · (1 + slope(f)·u(x)) · (1 − shadow(f)·s(x))
// where
//   gain(f)  = (1 + swing·sin(2π t / swing_period)) · (1 + flicker·n_f),
//              n_f uniform in [−1, 1], drawn per frame (n_0 = 0);
//   slope(f) = side_light · sin(2π t / side_light_period): a light moving from
//              one side of the face to the other and back; u(x) ∈ [−1, 1] is the
//              image column across the face's box in that frame (−1 at its left
//              edge, +1 at its right, held beyond them), so the face's sides are
//              ±side_light brighter or darker at the extremes and the light
//              crosses from one extreme to the other in half a period;
//   shadow(f) = shadow_depth, faded in linearly over shadow_fade_s from frame 0;
//              s(x) is 1 left of a soft vertical edge fixed in the image (the
//              caller puts it at the face's centre in frame 0, a quarter of the
//              face wide) and 0 right of it: a cast shadow the head moves under.
// Frame 0 is lit as with no lighting change unless the shadow is there from
// the start (shadow_fade_s = 0), so the tracker trains on the light of frame 0
// and is judged on how it copes with the change. The factor depends on the
// column only.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace face::synth {

struct LightingOptions {
  float gain_swing = 0.0f;             // global gain ±this (0.3: ±30%; 0: none)
  float gain_swing_period_s = 8.0f;    // one full up-down cycle
  float side_light = 0.0f;             // the face's sides ±this brighter/darker at the extremes (0: none)
  float side_light_period_s = 10.0f;   // one full cycle: a sweep across the face takes half of it
  float flicker = 0.0f;                // per-frame random gain in [1 − this, 1 + this] (0: none)
  float shadow_depth = 0.0f;           // the shadowed side is this much darker (0.5: half as bright; 0: none)
  float shadow_fade_s = 2.0f;          // the shadow deepens from 0 over this long (0: there from frame 0)

  bool any() const { return gain_swing > 0 || side_light > 0 || flicker > 0 || shadow_depth > 0; }
  void Check() const;  // throws std::invalid_argument with a one-line reason
};

class Lighting {
 public:
  // `shadow_edge_x`, `shadow_soft_px`: where the shadow's edge is (image
  // column) and how wide its soft part is.
  Lighting(const LightingOptions& options, int frames, double fps, std::uint32_t seed, double shadow_edge_x,
           double shadow_soft_px);

  double gain(int f) const;          // gain(f) above
  double side_slope(int f) const;    // slope(f)
  double shadow_depth(int f) const;  // shadow(f)
  // The factor of column x in frame f for a face whose on-screen box spans
  // [face_left, face_right].
  double factor(int f, double x, double face_left, double face_right) const;

  // Multiplies frame f (CV_8UC3) in place, rounding and saturating;
  // `vertices_in_image` is its true mesh (the side light follows its box).
  void apply(int f, cv::Mat& bgr, const std::vector<Eigen::Vector2f>& vertices_in_image) const;

 private:
  LightingOptions options_;
  double fps_;
  std::vector<double> flicker_;  // n_f per frame
  double shadow_edge_x_, shadow_soft_px_;
};

}  // namespace face::synth
