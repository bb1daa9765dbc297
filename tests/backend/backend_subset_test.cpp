// Batches that list only some streams, and streams that join while others
// track, on the Vulkan backend (frames decoded in place into its mapped
// frame buffers while the previous batch runs), against each stream tracked
// alone on the CPU: every vertex within 0.1% of the face's width on every
// frame. Joining streams grow the frame store, whose buffers handed out for
// the next batch must survive that.
#include "backend/cpu_backend.h"
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "track/tracker.h"
#include "training_gate.h"

#include <cmath>
#include <numbers>

namespace face::testing {
namespace {

constexpr double kMaxVertexError = 1e-3;  // of the face width, on every frame

// backend_tracking_test's gentle motion without its roll, sway and blink, per stream phase.
State trajectory(const State& rest, int frame, float phase) { return gentle_motion(rest, frame, phase, /*lively=*/false); }

// One stream's face and its own CPU tracker, which sees exactly the frames
// the stream is listed with.
struct Stream {
  FaceScene scene;
  State rest;
  float phase;
  int next_frame = 1;
  std::optional<Tracker> alone;

  Stream(cv::Size size, std::uint32_t seed, float phase_)
      : scene(size, seed), rest(scene.rest(0.4f * static_cast<float>(size.width))), phase(phase_) {}
  State truth(int f) const { return trajectory(rest, f, phase); }
  cv::Mat frame(int f) const { return scene.grey_at(truth(f)); }
  void start_alone(const std::shared_ptr<const SfiLayouts>& layouts) {
    alone.emplace(scene.geometry(), scene.camera(), truth(0), frame(0), TrackerOptions{}, layouts);
  }
};

// The listed streams' next frames, decoded into the tracker's frame buffers.
std::vector<StreamFrame> decode(MultiTracker& tracker, std::vector<Stream>& streams, const std::vector<int>& listed) {
  std::vector<StreamFrame> frames;
  for (int s : listed) {
    cv::Mat buffer = tracker.frame_buffer(s, streams[s].scene.size());
    streams[s].frame(streams[s].next_frame).copyTo(buffer);
    frames.push_back({s, buffer});
  }
  return frames;
}

// Checks a batch's results against each stream tracked alone, and moves the streams on.
void check_batch(std::vector<Stream>& streams, std::span<const StreamFrame> submitted,
                 const std::vector<TrackedFrame>& got, const std::string& what) {
  ASSERT_EQ(got.size(), submitted.size()) << what;
  for (std::size_t i = 0; i < submitted.size(); ++i) {
    Stream& st = streams[submitted[i].stream];
    const TrackedFrame want = st.alone->track(st.frame(st.next_frame));
    const double e = st.scene.max_vertex_error(got[i].state, want.state);
    EXPECT_LE(e, kMaxVertexError) << what << ", stream " << submitted[i].stream << ", its frame " << st.next_frame;
    EXPECT_EQ(got[i].success, want.success) << what << ", stream " << submitted[i].stream;
    ++st.next_frame;
  }
}

// Three streams of different faces and phases; the third's frames of `third`.
std::vector<Stream> three_streams(cv::Size third) {
  std::vector<Stream> streams;
  streams.emplace_back(cv::Size{240, 192}, 3, 0.0f);
  streams.emplace_back(cv::Size{237, 189}, 4, 0.7f);
  streams.emplace_back(third, 5, 1.4f);
  return streams;
}

using SubsetTest = VulkanBackendTest;

TEST_F(SubsetTest, StreamsSittingOutBatchesFollowTheirOwnCpuTrack) {
  const auto layouts = test_layouts();
  std::vector<Stream> streams = three_streams({240, 192});
  MultiTracker vulkan({}, make_backend(layouts), layouts);
  for (Stream& st : streams) {
    st.start_alone(layouts);
    vulkan.add_stream(st.scene.geometry(), st.scene.camera(), st.truth(0), st.frame(0));
  }
  // Each stream sits out some batches, one of them several in a row.
  const std::vector<std::vector<int>> batches = {{0, 1, 2}, {0, 2}, {1}, {0, 1}, {2, 0}, {2},
                                                 {1, 2}, {0}, {0}, {0, 1, 2}, {2, 1}, {1, 0, 2}};
  std::vector<StreamFrame> frames = decode(vulkan, streams, batches[0]);
  for (std::size_t k = 0; k < batches.size(); ++k) {
    vulkan.submit(frames);
    const std::vector<StreamFrame> submitted = frames;
    // While the device works: the next batch's frames, into buffers the
    // running batch does not read (a stream's next frame index is known now).
    std::vector<int> ahead(streams.size(), 0);
    for (const StreamFrame& f : submitted) ahead[f.stream] = 1;
    if (k + 1 < batches.size()) {
      for (int s : batches[k + 1]) streams[s].next_frame += ahead[s];
      frames = decode(vulkan, streams, batches[k + 1]);
      for (int s : batches[k + 1]) streams[s].next_frame -= ahead[s];
    }
    check_batch(streams, submitted, vulkan.collect(), "batch " + std::to_string(k));
  }
}

TEST_F(SubsetTest, StreamsJoiningWhileOthersTrackFollowTheCpuTrack) {
  const auto layouts = test_layouts();
  std::vector<Stream> streams = three_streams({250, 200});
  MultiTracker vulkan({}, make_backend(layouts), layouts);
  auto gate = std::make_shared<Gate>();
  vulkan.set_training_hook(Gate::hook(gate, 2));
  const OpenAtExit opener{gate};
  for (Stream& st : streams) st.start_alone(layouts);
  vulkan.add_stream(streams[0].scene.geometry(), streams[0].scene.camera(), streams[0].truth(0), streams[0].frame(0));
  for (int s = 1; s < 3; ++s)
    ASSERT_EQ(vulkan.add_stream_async(streams[s].scene.geometry(), streams[s].scene.camera(), streams[s].truth(0),
                                      streams[s].frame(0)),
              s);
  // Stream 1 joins whenever its training is done (at the end of a collect()
  // or the start of a submit(), after the next frames were decoded); stream 2
  // is held back by the gate, then taken in on purpose right after the
  // others' frames were decoded into the frame store it grows.
  auto ready_streams = [&] {
    std::vector<int> out;
    for (int s = 0; s < 3; ++s)
      if (vulkan.ready(s)) out.push_back(s);
    return out;
  };
  int after_all = 0;
  for (int k = 0; after_all < 6; ++k) {
    ASSERT_LT(k, 100000) << "stream 1 never became ready";
    std::vector<int> listed = ready_streams();
    std::vector<StreamFrame> frames = decode(vulkan, streams, listed);
    if (k == 3) {
      EXPECT_FALSE(vulkan.ready(2)) << "held by the gate";
      gate->open();
      vulkan.wait_ready(2);
    }
    vulkan.submit(frames);
    check_batch(streams, frames, vulkan.collect(), "batch " + std::to_string(k));
    if (listed.size() == 3) ++after_all;
  }
  for (int s = 0; s < 3; ++s) EXPECT_GT(streams[s].next_frame, 6) << "stream " << s << " tracked";
}

}  // namespace
}  // namespace face::testing
