#pragma once
// The states of one face of a several-face sequence: its own head motion and
// expressions (make_trajectory, seeded per face) carried along its scenario
// plan, the head turned to face the camera wherever the plan takes it.

#include "model/face_state.h"
#include "synth/scenario.h"
#include "synth/scene.h"
#include "synth/trajectory.h"

#include <vector>

namespace face::synth {

// `motion` gives the frame count, frame rate, seed and the bounds of the
// face's own motion (relative to where its plan puts it). Frame 0 is neutral
// and faces the camera. Depth changes of the plan keep the face's own motion
// in proportion.
std::vector<State> walk_states(const Scene& scene, int person, const FacePlan& plan, const TrajectoryOptions& motion,
                               float face_px);

}  // namespace face::synth
