#pragma once
// Drawing a tracked (or true) mesh over a frame, to look at how well it sits.

#include "io/track_csv.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace face::synth {

// Antialiased wireframe of `triangles` at `vertices_in_image` (pixel centres at
// integers); each shared edge is drawn once. Vertices outside the frame or not
// finite are skipped with their edges. `vertex_radius` > 0 also marks vertices.
void draw_mesh_overlay(cv::Mat& bgr, const std::vector<Eigen::Vector2f>& vertices_in_image,
                       const std::vector<std::array<int, 3>>& triangles, cv::Scalar colour, int thickness = 1,
                       int vertex_radius = 0);

// A track's mesh for one frame: green (or with `by_face_id` its face's colour,
// face_colour) where the frame is tracked, red where the tracker marks it lost
// (success = 0).
void draw_tracked_mesh(cv::Mat& bgr, const TrackRow& row, const std::vector<std::array<int, 3>>& triangles,
                       bool by_face_id = false);

// The colour of a single face's true mesh (green), and one colour per face id
// for several faces (id 0 green as well; distinct for the next few ids).
inline const cv::Scalar kTruthColour(80, 255, 80);
cv::Scalar face_colour(int id);

// The face's id written just above its mesh's box, in `colour` on a dark edge.
void draw_face_id(cv::Mat& bgr, const std::vector<Eigen::Vector2f>& vertices_in_image, int id, cv::Scalar colour);

}  // namespace face::synth
