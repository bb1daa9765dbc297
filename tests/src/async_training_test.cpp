// Training beside tracking (MultiTracker::add_stream_async, retraining after
// a cut) and batches that list only some streams, on the CPU backend: the
// other streams' frames keep coming, tracked exactly as if the training
// stream did not exist, and a stream that joins late tracks exactly as one
// added synchronously would. A gate in the training hook holds a training
// back, so "beside" is shown without any timing.
#include "backend/cpu_backend.h"
#include "face_scene.h"
#include "test_data.h"
#include "track/multi_tracker.h"
#include "training_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace face {
namespace {

using testing::FaceScene;
using testing::Gate;
using testing::OpenAtExit;

std::shared_ptr<const SfiLayouts> layouts() {
  static const auto shared = SfiLayouts::build(testing::candide());
  return shared;
}

// A face moving smoothly; `phase` makes each stream's motion its own.
struct MovingFace {
  FaceScene scene;
  State rest;
  float phase;
  MovingFace(std::uint32_t seed, float phase_)
      : scene({240, 192}, seed), rest(scene.rest(100.0f)), phase(phase_) {}
  State truth(int f) const {
    const float t = static_cast<float>(f) / 25.0f;
    constexpr float k2pi = 2.0f * std::numbers::pi_v<float>;
    State b = rest;
    b[kRy] = 10.0f * std::sin(k2pi * t / 2.4f + phase);
    b[kRx] = 4.0f * std::sin(k2pi * t / 3.1f + phase);
    b[kTx] += 0.05f * std::sin(k2pi * t / 3.3f + phase);
    return b;
  }
  cv::Mat frame(int f) const { return scene.grey_at(truth(f)); }
};

MultiTracker cpu_tracker(int training_threads = 1, const TrackerOptions& options = {}) {
  CpuBackendOptions o;
  o.threads = 1;
  return MultiTracker(options, std::make_unique<CpuBackend>(layouts(), o), layouts(), training_threads);
}

int add(MultiTracker& tracker, const MovingFace& face) {
  return tracker.add_stream(face.scene.geometry(), face.scene.camera(), face.truth(0), face.frame(0));
}

int add_async(MultiTracker& tracker, const MovingFace& face) {
  return tracker.add_stream_async(face.scene.geometry(), face.scene.camera(), face.truth(0), face.frame(0));
}

void expect_same(const TrackedFrame& got, const TrackedFrame& want, const std::string& what) {
  EXPECT_EQ(got.state, want.state) << what;
  EXPECT_EQ(got.success, want.success) << what;
  EXPECT_EQ(got.normalized_residual, want.normalized_residual) << what;
}

TEST(AsyncTraining, OtherStreamsAreTrackedWhileOneTrainsAndItJoinsAsIfAddedAtOnce) {
  const MovingFace a(3, 0.0f), b(5, 1.0f), c(7, 2.0f);
  MultiTracker alone = cpu_tracker();  // a and b, never a third stream
  add(alone, a);
  add(alone, b);
  MultiTracker c_alone = cpu_tracker();  // c added synchronously, tracked alone
  add(c_alone, c);

  auto gate = std::make_shared<Gate>();
  MultiTracker beside = cpu_tracker();
  beside.set_training_hook(Gate::hook(gate));
  const OpenAtExit opener{gate};
  add(beside, a);
  add(beside, b);
  EXPECT_TRUE(beside.ready(0));
  ASSERT_EQ(add_async(beside, c), 2);
  gate->wait_for_waiter();  // c's training has started and is held

  constexpr int kWhileTraining = 6, kAfter = 6;
  int f = 1;
  for (; f <= kWhileTraining; ++f) {
    ASSERT_EQ(beside.status(2), StreamStatus::kTraining) << "held by the gate";
    const cv::Mat fa = a.frame(f), fb = b.frame(f);
    const std::vector<StreamFrame> listed = {{0, fa}, {1, fb}};
    const std::vector<TrackedFrame> got = beside.track(listed);
    const std::vector<cv::Mat> both = {fa, fb};
    const std::vector<TrackedFrame> want = alone.track(both);
    ASSERT_EQ(got.size(), 2u);
    for (int s = 0; s < 2; ++s) expect_same(got[s], want[s], "frame " + std::to_string(f) + ", stream " + std::to_string(s));

    const std::vector<StreamFrame> with_c = {{0, fa}, {2, c.frame(f)}};
    EXPECT_THROW(beside.submit(with_c), std::logic_error) << "a stream still training cannot be listed";
    const TrackedFrame report = beside.untracked(2);
    EXPECT_FALSE(report.success);
    EXPECT_EQ(report.loss, LossReason::kTraining);
    EXPECT_EQ(report.confidence, 0.0f);
    EXPECT_EQ(report.state, c.truth(0)) << "it will start where it was added";
    const cv::Mat buffer = beside.frame_buffer(2, c.scene.size());
    EXPECT_EQ(buffer.size(), c.scene.size());
    EXPECT_EQ(buffer.type(), CV_8UC1);
  }
  gate->open();
  beside.wait_ready(2);
  EXPECT_TRUE(beside.ready(2));
  EXPECT_GT(beside.training_seconds(2), 0.0);

  for (int k = 1; k <= kAfter; ++k, ++f) {
    const cv::Mat fa = a.frame(f), fb = b.frame(f), fc = c.frame(k);
    // In any order: the results come back in the order listed.
    const std::vector<StreamFrame> listed = {{2, fc}, {0, fa}, {1, fb}};
    const std::vector<TrackedFrame> got = beside.track(listed);
    const std::vector<cv::Mat> both = {fa, fb};
    const std::vector<TrackedFrame> want = alone.track(both);
    const TrackedFrame want_c = c_alone.track(std::span<const cv::Mat>(&fc, 1))[0];
    ASSERT_EQ(got.size(), 3u);
    const std::string at = "frame " + std::to_string(f);
    expect_same(got[0], want_c, at + ", the joined stream");
    expect_same(got[1], want[0], at + ", stream 0");
    expect_same(got[2], want[1], at + ", stream 1");
    EXPECT_TRUE(got[0].success) << at;
    EXPECT_LT(c.scene.max_vertex_error(got[0].state, c.truth(k)), 0.05) << at << ": the joined stream tracks its face";
  }
}

TEST(AsyncTraining, AStreamRetrainedAfterACutSitsOutWhileTheOthersGoOn) {
  // Stream 1 cuts to another face (another texture: a normalized residual
  // of about 0.6 where its own face gives 0.15-0.2, so the thresholds are
  // lowered to 0.45 to call it a change); the relocator (the truth, standing
  // in for the detector) finds it, it still does not match, and the stream
  // is retrained, held back by the gate while stream 0 goes on.
  const MovingFace a(3, 0.0f), b(5, 1.0f), d(11, 2.0f);
  TrackerOptions options;
  options.lost_residual = 0.45f;
  options.recovery.retrain_residual = 0.45f;
  constexpr int kCut = 8, kHeld = 4;
  MultiTracker alone = cpu_tracker(1, options);
  add(alone, a);
  auto gate = std::make_shared<Gate>();
  MultiTracker tracker = cpu_tracker(1, options);
  tracker.set_training_hook(Gate::hook(gate));
  const OpenAtExit opener{gate};
  add(tracker, a);
  add(tracker, b);
  int f = 1;
  tracker.set_relocator([&](int s, const cv::Mat&) -> std::optional<State> {
    if (s == 1 && f >= kCut) return d.truth(f);
    return std::nullopt;
  });
  int retrained_at = -1, untracked = 0, tracked_after = 0;
  for (; f < 40 && tracked_after < 8; ++f) {
    const cv::Mat fa = a.frame(f), f1 = f < kCut ? b.frame(f) : d.frame(f);
    std::vector<StreamFrame> listed = {{0, fa}};
    if (tracker.ready(1)) listed.push_back({1, f1});
    const std::vector<TrackedFrame> got = tracker.track(listed);
    const TrackedFrame want = alone.track(std::span<const cv::Mat>(&fa, 1))[0];
    expect_same(got[0], want, "frame " + std::to_string(f) + ", stream 0");
    if (listed.size() == 1) {
      ++untracked;
      EXPECT_EQ(tracker.untracked(1).loss, LossReason::kTraining);
      if (untracked == kHeld) {
        gate->open();
        tracker.wait_ready(1);
      }
      continue;
    }
    const TrackedFrame& t = got[1];
    if (std::getenv("CCA_TEST_VERBOSE"))
      std::printf("f=%d success=%d loss=%s nr=%.3f relocated=%d retrained=%d\n", f, t.success,
                  std::string(to_string(t.loss)).c_str(), t.normalized_residual, t.relocated, t.retrained);
    if (f < kCut) {
      EXPECT_TRUE(t.success) << "frame " << f << " before the cut";
    }
    if (t.retrained) {
      EXPECT_EQ(retrained_at, -1) << "retrained once";
      retrained_at = f;
      EXPECT_EQ(tracker.status(1), StreamStatus::kTraining) << "until its new model is in";
      EXPECT_EQ(tracker.state(1), d.truth(f)) << "it restarts where the face was found";
      gate->wait_for_waiter();
    }
    if (untracked == kHeld && !t.retrained) {
      ++tracked_after;
      EXPECT_LT(d.scene.max_vertex_error(t.state, d.truth(f)), 0.05) << "frame " << f << ": the new face is tracked";
    }
  }
  EXPECT_GE(retrained_at, kCut + 1) << "after the cut, once the relocated face kept mismatching";
  EXPECT_LE(retrained_at, kCut + 6);
  EXPECT_EQ(untracked, kHeld) << "its frames were skipped only while the gate held its training";
  EXPECT_EQ(tracked_after, 8);
  EXPECT_EQ(tracker.retrain_count(1), 1);
}

TEST(AsyncTraining, BatchesOfSomeStreamsLeaveTheOthersUntouched) {
  // Three streams, each sitting out now and then, frames decoded into the
  // tracker's buffers while the previous batch is pending: every stream's
  // results are those of tracking its own frames alone.
  const std::vector<MovingFace> faces = {{3, 0.0f}, {5, 1.0f}, {7, 2.0f}};
  MultiTracker together = cpu_tracker();
  std::vector<MultiTracker> alone;
  for (const MovingFace& face : faces) {
    add(together, face);
    alone.push_back(cpu_tracker());
    add(alone.back(), face);
  }
  std::vector<int> next_frame(faces.size(), 1);
  constexpr int kBatches = 12;
  auto listed_in = [](int batch, int s) { return batch == 0 || (batch + s) % 3 != 0 || (s == 2 && batch > 6); };
  auto decode = [&](int batch) {
    std::vector<StreamFrame> frames;
    for (int s = 0; s < 3; ++s)
      if (listed_in(batch, s)) {
        cv::Mat buffer = together.frame_buffer(s, faces[s].scene.size());
        faces[s].frame(next_frame[s]).copyTo(buffer);
        frames.push_back({s, buffer});
      }
    return frames;
  };
  std::vector<StreamFrame> frames = decode(0);
  for (int batch = 0; batch < kBatches; ++batch) {
    together.submit(frames);
    const std::vector<StreamFrame> submitted = frames;
    for (const StreamFrame& sf : submitted) ++next_frame[sf.stream];
    frames = decode(batch + 1);  // the next batch's frames, while this one is pending
    const std::vector<TrackedFrame> got = together.collect();
    ASSERT_EQ(got.size(), submitted.size());
    for (std::size_t i = 0; i < submitted.size(); ++i) {
      const int s = submitted[i].stream;
      const cv::Mat own = faces[s].frame(next_frame[s] - 1);
      const TrackedFrame want = alone[s].track(std::span<const cv::Mat>(&own, 1))[0];
      expect_same(got[i], want, "batch " + std::to_string(batch) + ", stream " + std::to_string(s));
    }
  }
  for (int s = 0; s < 3; ++s) EXPECT_EQ(together.state(s), alone[s].state(0)) << "stream " << s;
}

TEST(AsyncTraining, TheAllStreamsTrackWaitsForModelsStillTraining) {
  const MovingFace a(3, 0.0f), b(5, 1.0f);
  MultiTracker sync = cpu_tracker();
  add(sync, a);
  add(sync, b);
  MultiTracker async = cpu_tracker(2);
  add_async(async, a);
  add_async(async, b);
  for (int f = 1; f <= 3; ++f) {
    const std::vector<cv::Mat> both = {a.frame(f), b.frame(f)};
    const std::vector<TrackedFrame> want = sync.track(both);
    const std::vector<TrackedFrame> got = async.track(both);
    for (int s = 0; s < 2; ++s) expect_same(got[s], want[s], "frame " + std::to_string(f));
  }
}

TEST(AsyncTraining, ATrainingFailureSurfacesOnTheCallersThreadAsItWas) {
  const MovingFace a(3, 0.0f);
  MultiTracker tracker = cpu_tracker();
  add(tracker, a);
  State away = a.truth(0);
  away[kTx] += 40.0f * a.scene.geometry().face_width();  // far outside the frame: nothing to sample
  const int s = tracker.add_stream_async(a.scene.geometry(), a.scene.camera(), away, a.frame(0));
  EXPECT_THROW(tracker.wait_ready(s), std::invalid_argument);
  EXPECT_EQ(tracker.status(s), StreamStatus::kFailed);
  EXPECT_THROW(tracker.wait_ready(s), std::invalid_argument) << "every time it is asked";
  const cv::Mat frame = a.frame(1);
  const std::vector<StreamFrame> listed = {{s, frame}};
  try {
    tracker.submit(listed);
    ADD_FAILURE() << "a failed stream was listed without an error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("training failed"), std::string::npos) << e.what();
  }
  const std::vector<StreamFrame> other = {{0, frame}};
  EXPECT_EQ(tracker.track(other).size(), 1u) << "the other streams go on";
}

TEST(AsyncTraining, MisuseIsAClearError) {
  const MovingFace a(3, 0.0f);
  MultiTracker tracker = cpu_tracker();
  add(tracker, a);
  const cv::Mat frame = a.frame(1);
  const std::vector<StreamFrame> twice = {{0, frame}, {0, frame}};
  EXPECT_THROW(tracker.submit(twice), std::invalid_argument);
  const std::vector<StreamFrame> unknown = {{3, frame}};
  EXPECT_THROW(tracker.submit(unknown), std::out_of_range);
  const cv::Mat colour(frame.size(), CV_8UC3);
  EXPECT_THROW(tracker.add_stream_async(a.scene.geometry(), a.scene.camera(), a.truth(0), colour),
               std::invalid_argument);
  EXPECT_THROW(cpu_tracker(0), std::invalid_argument);
  const std::vector<StreamFrame> one = {{0, frame}};
  tracker.submit(one);
  // A stream may be added while a batch is pending; waiting for it may not.
  const int s = add_async(tracker, a);
  EXPECT_THROW(tracker.wait_ready(s), std::logic_error);
  EXPECT_EQ(tracker.collect().size(), 1u);
  tracker.wait_ready(s);
  EXPECT_TRUE(tracker.ready(s));
}

TEST(AsyncTraining, DestroyingTheTrackerWithTrainingsQueuedEndsThem) {
  const MovingFace a(3, 0.0f);
  MultiTracker tracker = cpu_tracker();
  for (int i = 0; i < 4; ++i) add_async(tracker, a);
  // The destructor drops the queued trainings and joins the running one.
}

}  // namespace
}  // namespace face
