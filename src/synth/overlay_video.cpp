#include "synth/overlay_video.h"

#include "io/atomic_file.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "model/mesh_orientation.h"
#include "synth/overlay.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <map>
#include <stdexcept>
#include <system_error>

namespace face::synth {

void OverlayOptions::Check() const {
  if (video.empty() || track_csv.empty() || out.empty())
    throw std::invalid_argument("overlay needs VIDEO TRACK.csv OUT");
  if (png_every < 0) throw std::invalid_argument("--png-every must be 0 (none) or positive");
  if (png_every > 0 && png_dir.empty()) throw std::invalid_argument("--png-every needs --png-dir DIR");
}

int write_overlay_video(const CandideModel& model, const OverlayOptions& options) {
  options.Check();
  const std::vector<TrackRow> rows = read_track_csv(options.track_csv);
  std::map<int, std::vector<const TrackRow*>> rows_of_frame;  // several with several faces
  bool several_faces = false;
  for (const TrackRow& row : rows) {
    if (static_cast<int>(row.vertices_in_image.size()) != model.vertex_count())
      throw std::runtime_error("'" + options.track_csv.string() + "' has " +
                               std::to_string(row.vertices_in_image.size()) + " vertices per row; the model has " +
                               std::to_string(model.vertex_count()));
    auto& here = rows_of_frame[row.frame];
    here.push_back(&row);
    several_faces |= row.face_id != 0 || here.size() > 1;
  }
  VideoReader reader(options.video);
  if (options.png_every > 0) {
    std::error_code error;
    std::filesystem::create_directories(options.png_dir, error);
    if (error || !std::filesystem::is_directory(options.png_dir))
      throw std::runtime_error("cannot create the PNG folder '" + options.png_dir.string() + "'");
  }
  const VideoCodec codec = options.out.extension() == ".avi" ? VideoCodec::kMjpeg : VideoCodec::kH264;
  AtomicVideoWriter writer(options.out, reader.fps(), reader.size(), codec);
  const auto triangles = outward_triangles(model);
  cv::Mat frame;
  // Up to the track's last frame: a track of the first N frames gives an N-frame overlay.
  const int last = rows_of_frame.empty() ? -1 : rows_of_frame.rbegin()->first;
  int f = 0;
  for (; f <= last && reader.read(frame); ++f) {
    if (frame.type() != CV_8UC3) cv::cvtColor(to_grey(frame), frame, cv::COLOR_GRAY2BGR);
    if (const auto it = rows_of_frame.find(f); it != rows_of_frame.end())
      for (const TrackRow* row : it->second) {
        draw_tracked_mesh(frame, *row, triangles, several_faces);
        if (several_faces) draw_face_id(frame, row->vertices_in_image, row->face_id, face_colour(row->face_id));
      }
    cv::putText(frame, std::to_string(f), cv::Point(4, 14), cv::FONT_HERSHEY_PLAIN, 1.0, cv::Scalar(255, 255, 255));
    writer.write(frame);
    if (options.png_every > 0 && f % options.png_every == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", f);
      const std::filesystem::path target = options.png_dir / name, temporary = temporary_path_for(target);
      if (!cv::imwrite(temporary.string(), frame)) throw std::runtime_error("cannot write '" + target.string() + "'");
      commit_temporary(temporary, target);
    }
  }
  writer.commit();
  return f;
}

}  // namespace face::synth
