#pragma once
// cca-track's main loop over all its inputs: each round takes the frame of
// every input that has one decoded (a source that is slow, or waits for a
// model still training, does not hold up the others), tracks all their
// faces in one batch of the shared MultiTracker, and hands each input its
// results. Runs until every input has ended, failed, or the user stopped
// the run (StopRequest).

#include "video_job.h"

#include <functional>
#include <memory>
#include <vector>

namespace face::tools {

// Runs every job to its end; `progress` gets the frames done so far (all
// inputs together) after each round.
void track_all(std::vector<std::unique_ptr<VideoJob>>& jobs, MultiTracker& tracker, DecodeSignal& signal,
               const std::function<void(int)>& progress);

}  // namespace face::tools
