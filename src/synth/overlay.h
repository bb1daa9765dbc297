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

// A track's mesh for one frame: green where the frame is tracked, red where
// the tracker marks it lost (success = 0).
void draw_tracked_mesh(cv::Mat& bgr, const TrackRow& row, const std::vector<std::array<int, 3>>& triangles);

}  // namespace face::synth
