#pragma once
// cca-bench --startup: how long streams take to start when each trains its
// own model (MultiTracker::add_stream_async on 1 or more training threads,
// then registered with the backend), and what one training beside the
// tracking costs the other streams' frames.

#include "bench_run.h"

#include <string>

namespace face::tools {

struct StartupFigure {
  std::string backend;
  int streams = 0, threads = 0;  // training threads
  double total_s = 0;            // from the first add to the last stream ready (wall)
  double per_stream_s = 0;       // total_s / streams
  // Process CPU time per stream meanwhile (every thread): steadier than wall
  // time on a loaded machine.
  double cpu_s_per_stream = 0;
};

StartupFigure time_startup(const BenchSequence& sequence, const BenchSettings& settings, int streams, int threads);

// `streams` streams tracked in batches (wall time per batch of all of them)
// before, and while, one more stream trains on a training thread; and, for
// comparison, how long a stream added synchronously (add_stream, training on
// the tracking thread, as before issue 17) holds the next batch up.
struct BesideFigure {
  std::string backend;
  int streams = 0;
  int frames_before = 0, frames_while_training = 0;
  double ms_per_frame_before = 0, ms_per_frame_while_training = 0;
  double max_ms_while_training = 0;  // the slowest batch while it trained
  double training_s = 0;             // wall time until the new stream was ready
  double sync_stall_ms = 0;          // wall time of a synchronous add_stream
};

BesideFigure time_training_beside(const BenchSequence& sequence, const BenchSettings& settings, int streams);

}  // namespace face::tools
