#pragma once
// Where cca-bench's frames come from: a built-in synthetic sequence, or the
// first frames of any video (with its INIT.json, or "auto" to detect the face),
// decoded to grey once and kept in memory so that the timing covers tracking
// only. Decoding is timed on its own, for the end-to-end figure.

#include "bench_run.h"
#include "model/candide_model.h"

#include <memory>
#include <string>

namespace face::tools {

struct LoadedSequence {
  BenchSequence frames;
  std::string description;      // what the frames are, for the report
  double decode_ms_per_frame = 0;  // reading + converting to grey (0 for the synthetic one)
  std::shared_ptr<const void> keep_alive;  // owns what `frames.geometry` points to
};

LoadedSequence synthetic_sequence(const CandideModel& model, int frames);

// Throws std::runtime_error when the video cannot be read, has fewer than 2
// frames, or the face cannot be found or fitted.
LoadedSequence video_sequence(const CandideModel& model, const std::string& video, const std::string& init,
                              int frames);

}  // namespace face::tools
