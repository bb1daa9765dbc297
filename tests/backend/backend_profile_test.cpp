// What --profile and debugging tools see of the Vulkan backend: every
// object it creates carries a debug-utils name saying what it is, set
// without a validation message; a profile over a few tracked frames has an
// entry per dispatch kind (shader and stage) with min ≤ median ≤ max
// positive device times and one sample per frame.
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "track/multi_tracker.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace face::testing {
namespace {

using ProfileTest = VulkanBackendTest;

// Every name set, by object type.
struct NameLog {
  std::mutex mutex;
  std::map<VkObjectType, std::set<std::string>> names;
  bool has(VkObjectType type, const std::string& part) {
    const std::lock_guard lock(mutex);
    const auto& of_type = names[type];
    return std::any_of(of_type.begin(), of_type.end(),
                       [&](const std::string& n) { return n.find(part) != std::string::npos; });
  }
};

// `frames` frames of a variant-3 MultiTracker with `streams` streams, each
// closed as a profile frame.
void track_frames(MultiTracker& tracker, VulkanBackend& backend, int streams, int frames) {
  FaceScene scene({360, 288}, 7);
  const State rest = scene.rest(120.0f);
  const cv::Mat first = scene.grey_at(rest);
  for (int s = 0; s < streams; ++s) tracker.add_stream(scene.geometry(), scene.camera(), rest, first);
  for (int f = 1; f <= frames; ++f) {
    State b = rest;
    b[kRy] = 2.0f * static_cast<float>(f);
    const std::vector<cv::Mat> greys(static_cast<std::size_t>(streams), scene.grey_at(b));
    tracker.track(greys);
    backend.end_profile_frame();
  }
}

TEST_F(ProfileTest, NamesEveryObjectItCreates) {
  auto log = std::make_shared<NameLog>();
  VulkanBackendOptions o = options();
  o.profile = true;
  o.on_object_name = [log](VkObjectType type, std::string_view name) {
    const std::lock_guard lock(log->mutex);
    log->names[type].insert(std::string(name));
  };
  const auto layouts = test_layouts();
  auto owned = make_backend(layouts, o);
  VulkanBackend& backend = *owned;
  MultiTracker tracker({}, std::move(owned), layouts);
  track_frames(tracker, backend, 2, 2);

  const std::pair<VkObjectType, std::string> expected[] = {
      {VK_OBJECT_TYPE_DEVICE, "device"},
      {VK_OBJECT_TYPE_QUEUE, "queue"},
      {VK_OBJECT_TYPE_COMMAND_POOL, "command pool"},
      {VK_OBJECT_TYPE_COMMAND_BUFFER, "call"},
      {VK_OBJECT_TYPE_FENCE, "call done"},
      {VK_OBJECT_TYPE_QUERY_POOL, "timestamps"},
      {VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, "face set layout"},
      {VK_OBJECT_TYPE_PIPELINE_LAYOUT, "face pipeline layout"},
      {VK_OBJECT_TYPE_DESCRIPTOR_POOL, "descriptor pool"},
      {VK_OBJECT_TYPE_SHADER_MODULE, "solve.comp"},
      {VK_OBJECT_TYPE_SHADER_MODULE, "update_reference.comp"},
      {VK_OBJECT_TYPE_PIPELINE, "solve.comp pipeline"},
      {VK_OBJECT_TYPE_PIPELINE, "stats.comp pipeline"},
      {VK_OBJECT_TYPE_PIPELINE, "update_reference.comp pipeline"},
      {VK_OBJECT_TYPE_DESCRIPTOR_SET, "face set of stage 2"},
      {VK_OBJECT_TYPE_BUFFER, "stage 0 (SFI_1) G and x_ref"},
      {VK_OBJECT_TYPE_BUFFER, "stage 2 (SFI_2) bias"},
      {VK_OBJECT_TYPE_BUFFER, "SFI_3 pixel words"},
      {VK_OBJECT_TYPE_BUFFER, "frames"},
      {VK_OBJECT_TYPE_BUFFER, "call patch maps"},
      {VK_OBJECT_TYPE_DEVICE_MEMORY, "stage 1 (SFI_3) G and x_ref"},
      {VK_OBJECT_TYPE_BUFFER_VIEW, "stage 0 (SFI_1) G and x_ref"},
  };
  for (const auto& [type, part] : expected)
    EXPECT_TRUE(log->has(type, part)) << "no object of type " << type << " named '..." << part << "...'";
  for (const auto& [type, names] : log->names)
    for (const std::string& n : names) EXPECT_FALSE(n.empty()) << "type " << type;
}  // TearDown fails the test on any validation message, naming included.

TEST_F(ProfileTest, HasAnEntryPerDispatchKindAndOneSamplePerFrame) {
  constexpr int kFrames = 3, kStreams = 2;
  VulkanBackendOptions o = options();
  o.profile = true;
  const auto layouts = test_layouts();
  auto owned = make_backend(layouts, o);
  VulkanBackend& backend = *owned;
  TrackerOptions tracking;
  tracking.alpha = 0.9f;  // so that the reference update runs
  MultiTracker tracker(tracking, std::move(owned), layouts);
  track_frames(tracker, backend, kStreams, kFrames);

  const vulkan::ProfileReport report = backend.profile();
  EXPECT_EQ(report.frames, kFrames);
  std::set<std::pair<std::string, int>> kinds;
  std::uint64_t dispatches = 0;
  for (const vulkan::ShaderTimes& t : report.shaders) {
    SCOPED_TRACE(t.shader + " stage " + std::to_string(t.stage) + " " + t.sfi);
    kinds.insert({t.shader, t.stage});
    EXPECT_EQ(t.frames, kFrames);
    EXPECT_GT(t.min_ms, 0.0);
    EXPECT_LE(t.min_ms, t.median_ms);
    EXPECT_LE(t.median_ms, t.max_ms);
    EXPECT_GE(t.total_ms, kFrames * t.min_ms * (1 - 1e-9));
    EXPECT_FALSE(t.sfi.empty());
    // A batch: per stage its commit, one step and one solve per iteration
    // (and the first step of the frame), its candidate update; then the
    // statistics (with SFI_1's candidate) and the results.
    std::uint64_t per_frame = 1;
    if (t.shader == "solve.comp") per_frame = tracking.iterations;
    if (t.shader == "step.comp") per_frame = tracking.iterations + (t.stage == 0 ? 1 : 0);
    EXPECT_EQ(t.dispatches, per_frame * kFrames);
    dispatches += t.dispatches;
  }
  const std::set<std::pair<std::string, int>> want = {
      {"commit.comp", 0}, {"commit.comp", 1}, {"commit.comp", 2}, {"step.comp", 0}, {"step.comp", 1},
      {"step.comp", 2},   {"solve.comp", 0},  {"solve.comp", 1},  {"solve.comp", 2}, {"stats.comp", 0},
      {"finish.comp", 0}, {"update_reference.comp", 1}, {"update_reference.comp", 2}};
  EXPECT_EQ(kinds, want);
  EXPECT_EQ(report.submits, static_cast<std::uint64_t>(kFrames)) << "one submit per frame of every stream";
  EXPECT_EQ(dispatches, 38u * kFrames);
  EXPECT_GT(report.frame_min_ms, 0.0);
  EXPECT_LE(report.frame_min_ms, report.frame_median_ms);
  EXPECT_LE(report.frame_median_ms, report.frame_max_ms);

  backend.reset_profile();
  EXPECT_EQ(backend.profile().frames, 0);
  EXPECT_TRUE(backend.profile().shaders.empty());
}

TEST_F(ProfileTest, IsEmptyWhileProfilingIsOff) {
  const auto layouts = test_layouts();
  auto owned = make_backend(layouts);
  VulkanBackend& backend = *owned;
  MultiTracker tracker({}, std::move(owned), layouts);
  track_frames(tracker, backend, 1, 1);
  EXPECT_EQ(backend.profile().frames, 0);
  EXPECT_TRUE(backend.profile().shaders.empty());
}

}  // namespace
}  // namespace face::testing
