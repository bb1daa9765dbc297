#pragma once
// dlib's landmarks for every frame of a video, kept in a CSV so that several
// tracks of the same video are judged without running dlib again:
// frame,found,lx_0..lx_67,ly_0..ly_67 (empty coordinates where found = 0).

#include "landmark_agreement.h"

#include <filesystem>
#include <vector>

namespace face {

void write_landmark_cache(const std::filesystem::path& path, const std::vector<Landmarks68>& frames);

// Throws std::runtime_error naming the file and line on malformed input.
std::vector<Landmarks68> read_landmark_cache(const std::filesystem::path& path);

}  // namespace face
