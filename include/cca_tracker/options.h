#pragma once
// How a Tracker runs: its backend, its detector and the tracker's tuning
// (the paper's values by default).

#include "cca_tracker/export.h"

#include <functional>
#include <string>
#include <string_view>

namespace cca_tracker {

struct CCA_TRACKER_API Options {
  // "cpu", "vulkan", or "auto": a Vulkan GPU when there is one, else the CPU
  // (a software Vulkan device such as lavapipe only when `device` names it).
  std::string backend = "auto";
  // Vulkan device index or case-insensitive name substring; empty:
  // $CCA_VK_DEVICE, then discrete > integrated > CPU.
  std::string device;
  // Face detector for Start::automatic() and relocation: "dlib" (68
  // landmarks), "haar" (a box: frontal pose only) or "auto" (dlib when built
  // in and its model is installed).
  std::string detector = "auto";
  // After a lost frame, look for the face with the detector (and retrain when
  // it has changed); false: wait for it where it was last seen.
  bool relocate = true;
  int variant = 3;        // 1, 2 or 3 stabilized face images (paper section 4)
  int iterations = 5;     // iterations per stage and frame (paper eq. 10)
  float alpha = 0.99f;    // reference update weight (paper eq. 11), in [0, 1]
  // Fractions of each update applied, at a stage's first iteration and at the
  // later ones, in (0, 1]; 1 and 1 are the paper's eq. 10. Damped steps keep
  // the iterations from overshooting, so that two backends' tracks agree
  // (docs/TRACKING.md, "Conditioning").
  float first_step = 0.4f;
  float step = 0.4f;
  // The eyes-and-brows stage's fraction at every iteration, in (0, 1]; 0: as
  // above. 1 reads blinks more fully, at some cost in how well two
  // backends agree (docs/TRACKING.md, "Blinks and the eyes' step").
  float eyes_step = 0.0f;
  // A second regression per stage, trained on perturbations this fraction of
  // the training ranges, for the iterations from refine_from on; 0: one
  // regression per stage, as the paper (docs/TRACKING.md, "Refinement").
  float refine_scale = 0.15f;
  int refine_from = 2;
  // The same for the animation units' ranges (what two damped iterations
  // leave of a fast expression change is larger than of a head motion).
  float refine_animation_scale = 0.5f;
  // Each frame starts this fraction of the last frame's head motion ahead, in [0, 1].
  float motion_prediction = 0.5f;
  bool train_invariance = true;  // train each stage to ignore the others' parameters
  // Training rows per stage that are changes of light (gains, offsets,
  // gradients of the first frame) with a zero target, so that the tracker
  // ignores light; 0: none, as the paper (docs/TRACKING.md, "Brightness rows
  // by default").
  int brightness_rows = 200;
  // Receives one line per decision worth knowing (device chosen, face found);
  // nothing is printed when empty.
  std::function<void(std::string_view line)> log;

  // Throws Error naming the first field that makes no sense.
  void check() const;
};

}  // namespace cca_tracker
