#pragma once
// Device time per dispatch kind (a shader in one tracker stage) and per
// frame, from timestamp queries written around each dispatch of a call.
// A frame is what the caller says it is (end_frame(); the tools call it
// after each MultiTracker::track, one frame of every stream). Everything is
// a no-op while profiling is off or when the queue has no timestamps. On
// lavapipe the timestamps cost about 50 µs per call, so time throughput with
// profiling off and switch it on for a few frames to see where the time goes.

#include "face_shaders.h"
#include "vk/command_buffer.h"
#include "vk/query_pool.h"

#include <compare>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace face::vulkan {

// One dispatch kind over the frames it ran in.
struct ShaderTimes {
  std::string shader;  // "solve.comp", ...
  int stage = 0;       // the tracker stage whose descriptor set it used
  std::string sfi;     // the SFI that stage samples, "SFI_1", ...
  std::uint64_t dispatches = 0;  // over all frames
  int frames = 0;                // frames it ran in (every frame, in a tracker)
  // Device ms per frame: the sum over the frame's dispatches of this kind.
  double min_ms = 0, median_ms = 0, max_ms = 0, total_ms = 0;
};

struct ProfileReport {
  int frames = 0;  // end_frame() calls since the last reset
  std::uint64_t submits = 0;  // profiled command buffers (calls) in those frames
  std::vector<ShaderTimes> shaders;  // in kernel order, then by stage
  // All dispatches of a frame together.
  double frame_min_ms = 0, frame_median_ms = 0, frame_max_ms = 0, total_ms = 0;
};

class ShaderProfile {
 public:
  // `max_dispatches`: the most dispatches one call (command buffer) records.
  ShaderProfile(const vkc::Device& device, bool enabled, std::uint32_t max_dispatches = 8);

  void set_enabled(bool enabled);
  bool active() const { return enabled_ && pool_.has_value(); }
  void begin(vkc::CommandBuffer& cmd);  // resets the queries at the start of a call
  void before(vkc::CommandBuffer& cmd, shaders::Kernel kernel, int stage, const std::string& sfi);
  void after(vkc::CommandBuffer& cmd);
  // After the call's fence: adds its timestamps to the current frame. The
  // dispatch list stays until the next begin(), so that a command buffer
  // recorded once and submitted again is collected again.
  void collect();
  void end_frame();  // closes the current frame (a frame without dispatches still counts)

  ProfileReport report() const;
  bool has_frames() const { return !frame_ms_.empty(); }
  void reset();

 private:
  struct Key {
    shaders::Kernel kernel;
    int stage;
    auto operator<=>(const Key&) const = default;
  };
  struct Pending {
    Key key;
    std::string sfi;
  };
  struct Series {
    std::string sfi;
    std::uint64_t dispatches = 0;          // in closed frames
    std::uint64_t current_dispatches = 0;  // in the frame still open
    double current_ms = 0;
    std::vector<double> frame_ms;
  };

  const vkc::Device& device_;
  std::uint32_t max_dispatches_;
  bool enabled_ = false;
  std::optional<vkc::TimestampQueryPool> pool_;  // made when first enabled; none without timestamps
  std::vector<Pending> pending_;
  std::map<Key, Series> series_;
  std::vector<double> frame_ms_;  // all dispatches of each closed frame
  std::uint64_t submits_ = 0, current_submits_ = 0;
  double current_frame_ms_ = 0;
};

}  // namespace face::vulkan
