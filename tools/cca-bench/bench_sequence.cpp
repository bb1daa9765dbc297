#include "bench_sequence.h"

#include "faces/initial_faces.h"
#include "io/video.h"
#include "synth/sequence.h"

#include <chrono>
#include <iostream>
#include <stdexcept>

namespace face::tools {

LoadedSequence synthetic_sequence(const CandideModel& model, int frames) {
  synth::SynthOptions options;
  options.trajectory.frames = frames + 1;
  options.out_dir = "(in memory)";  // required by the options, never written
  auto sequence = std::make_shared<synth::SyntheticSequence>(model, options);
  LoadedSequence out;
  out.frames.geometry = &sequence->scene().geometry();
  out.frames.camera = sequence->scene().camera();
  out.frames.first_state = sequence->state(0);
  for (int f = 0; f <= frames; ++f) out.frames.greys.push_back(to_grey(sequence->frame(f).bgr));
  out.description = "built-in synthetic sequence, " + std::to_string(frames + 1) + " frames of 360x288";
  out.keep_alive = std::move(sequence);
  return out;
}

LoadedSequence video_sequence(const CandideModel& model, const std::string& video, const std::string& init,
                              int frames) {
  VideoReader reader(video);
  LoadedSequence out;
  cv::Mat bgr;
  double decode_ms = 0;
  for (int f = 0; f <= frames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    if (!reader.read(bgr)) break;
    out.frames.greys.push_back(to_grey(bgr));
    decode_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  if (out.frames.greys.size() < 2) throw std::runtime_error("video '" + video + "' has fewer than 2 frames");
  out.decode_ms_per_frame = decode_ms / static_cast<double>(out.frames.greys.size());

  InitialFaces initial_faces(model, "auto", [](const std::string& line) { std::cerr << "cca-bench: " << line << "\n"; });
  const InitialFace face = initial_faces.resolve(init, out.frames.greys, video);
  auto geometry = std::make_shared<FaceGeometry>(model, face.shape_units);
  out.frames.geometry = geometry.get();
  out.frames.camera = face.camera;
  out.frames.first_state = face.state;
  out.description = "'" + video + "', first " + std::to_string(out.frames.greys.size()) + " frames of " +
                    std::to_string(reader.size().width) + "x" + std::to_string(reader.size().height);
  out.keep_alive = std::move(geometry);
  return out;
}

}  // namespace face::tools
