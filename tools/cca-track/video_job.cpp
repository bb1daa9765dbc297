#include "video_job.h"

#include "io/track_jsonl.h"
#include "synth/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iostream>
#include <stdexcept>

namespace face::tools {

VideoJob::VideoJob(std::string spec, JobSettings settings, const JobContext& context)
    : spec_(std::move(spec)), settings_(std::move(settings)), context_(context),
      faces_(context_.initial_faces, settings_.roster, spec_) {
  // Outputs first: an unwritable path fails before any decoding or training.
  if (!settings_.csv_path.empty()) {
    csv_ = std::make_unique<AtomicTextFile>(settings_.csv_path);
    csv_->stream() << track_csv_header(context_.model.vertex_count(), /*face_ids=*/true) << "\n";
  }
  std::unique_ptr<FrameSource> source;
  try {
    source = open_frame_source(spec_, settings_.source);
  } catch (const std::exception& e) {
    fail(e.what());
    return;
  }
  if (!settings_.overlay_path.empty())
    overlay_ = std::make_unique<AtomicVideoWriter>(settings_.overlay_path, source->fps(), source->size(),
                                                   VideoCodec::kH264);
  decoder_ = std::make_unique<DecodeAhead>(std::move(source), settings_.decode_ahead, overlay_ != nullptr,
                                           &context_.signal, settings_.keep_up);
}

bool VideoJob::live() const { return decoder_ && decoder_->source().live(); }

bool VideoJob::keeps_up() const { return decoder_ && decoder_->keeps_up(); }

int VideoJob::frame_count_hint() const {
  if (!decoder_) return 0;
  const int hint = decoder_->source().frame_count_hint();
  return settings_.max_frames > 0 && (hint < 0 || hint > settings_.max_frames) ? settings_.max_frames : hint;
}

void VideoJob::fail(const std::string& why) {
  status_ = Status::kFailed;
  failure_ = why;
  if (decoder_) decoder_->stop();
}

bool VideoJob::owns(int stream) const { return faces_.owns(stream); }

void VideoJob::find_start() {
  if (!running()) return;
  try {
    // --init auto fits each face's shape over the first frames (not worth the delay live).
    const std::size_t wanted =
        settings_.init == "auto" && !live() ? static_cast<std::size_t>(context_.initial_faces.auto_frames()) : 1;
    for (DecodedFrame f; backlog_.size() < wanted && decoder_->next(f);)
      if (!f.dropped) backlog_.push_back(std::move(f));
    if (backlog_.empty()) return fail("'" + spec_ + "' has no frame");
    frame_ = std::move(backlog_.front());
    backlog_.pop_front();
    std::vector<cv::Mat> first{frame_->grey};
    for (const DecodedFrame& f : backlog_) first.push_back(f.grey);
    if (settings_.init == "auto")
      faces_.find_start(first);
    else
      faces_.set_start(context_.initial_faces.resolve_faces(settings_.init, first, spec_), settings_.init);
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void VideoJob::start() {
  if (!running()) return;
  try {
    frame_done(faces_.start(*context_.tracker, timed()));
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

bool VideoJob::has_frame() {
  if (!running()) return false;
  if (frame_) return true;
  for (;;) {
    DecodedFrame f;
    if (!backlog_.empty()) {
      f = std::move(backlog_.front());
      backlog_.pop_front();
    } else {
      DecodeAhead::Poll poll;
      try {
        poll = decoder_->poll(f);
      } catch (const std::exception& e) {
        fail(e.what());
        return false;
      }
      if (poll == DecodeAhead::Poll::kWaiting) return false;
      if (poll == DecodeAhead::Poll::kEnded) {
        status_ = Status::kEnded;
        return false;
      }
    }
    if (settings_.max_frames > 0 && f.index >= settings_.max_frames) {
      status_ = Status::kEnded;
      decoder_->stop();
      return false;
    }
    frame_ = std::move(f);
    if (!frame_->dropped) return true;
    // A live frame that came while the tracker was behind: reported, not tracked.
    ++dropped_;
    frame_done(faces_.skip_frame(timed()));
  }
}

std::vector<StreamFrame> VideoJob::streams_to_track(bool& waits) {
  return faces_.streams_to_track(timed(), keeps_up(), waits);
}

std::optional<int> VideoJob::training_stream() const { return faces_.training_stream(); }

void VideoJob::finish_frame(std::span<const TrackedFrame> results) { frame_done(faces_.finish_frame(results)); }

void VideoJob::frame_done(const std::vector<FaceRow>& rows) {
  write_rows(rows);
  frame_.reset();
  ++frames_;
}

void VideoJob::write_rows(const std::vector<FaceRow>& rows) {
  for (const FaceRow& r : rows) {
    const TrackRow& row = r.row;
    if (csv_) write_track_row(csv_->stream(), row, /*face_ids=*/true);
    if (context_.json_lines) *context_.json_lines << track_json_line(row, spec_) << '\n';
  }
  if (context_.json_lines) context_.json_lines->flush();
  if (!overlay_) return;
  cv::Mat& bgr = frame_->bgr;
  if (bgr.empty()) bgr = cv::Mat(decoder_->source().size(), CV_8UC3, cv::Scalar::all(0));  // a dropped frame
  for (const FaceRow& r : rows) {
    const TrackRow& row = r.row;
    synth::draw_tracked_mesh(bgr, row, context_.model.triangles);
    const cv::Rect2f box = image_box(row);
    if (box.area() > 0)
      cv::putText(bgr, std::to_string(row.face_id), cv::Point(static_cast<int>(box.x), static_cast<int>(box.y) - 4),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, row.success ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), 2,
                  cv::LINE_AA);
  }
  overlay_->write(bgr);
}

std::optional<State> VideoJob::relocate(int stream, const cv::Mat& grey) { return faces_.relocate(stream, grey); }

bool VideoJob::close(const std::string& tool) {
  const bool ended_short = status_ != Status::kFailed && decoder_ && decoder_->finished() &&
                           !decoder_->source().early_end().empty();
  const std::string early = ended_short ? decoder_->source().early_end() : "";
  decoder_.reset();  // stops decoding
  if (status_ == Status::kRunning) status_ = Status::kEnded;
  if (frames_ == 0) {
    std::cerr << tool << ": error: " << (failure_.empty() ? "'" + spec_ + "' gave no frame" : failure_)
              << "; nothing written for it\n";
    return false;
  }
  if (faces_.face_count() == 0 && settings_.roster.max_faces == 1 && status_ != Status::kFailed) {
    // One face asked for and none ever found: an error, as a start given for a face that is not there would be.
    std::cerr << tool << ": error: --init auto: no face found in '" << spec_ << "' (searched at frame 0 and every "
              << settings_.roster.detect_every << " frames of its " << frames_ << "); nothing written for it\n";
    return false;
  }
  if (overlay_) overlay_->commit();
  const std::string where = csv_ ? " in " + settings_.csv_path : "";
  if (csv_) csv_->commit();
  std::cerr << tool << ": " << frames_ << " frames of " << spec_ << (csv_ ? " written" : " tracked") << ", "
            << faces_.face_count() << (faces_.face_count() == 1 ? " face, " : " faces, ") << faces_.lost() << " lost, "
            << faces_.relocated() << " restarted from the detector, " << faces_.retrained() << " retrained";
  if (dropped_ > 0) std::cerr << ", " << dropped_ << " dropped (the tracker fell behind the live source)";
  std::cerr << "\n";
  if (status_ == Status::kFailed) {
    std::cerr << tool << ": error: " << failure_ << "; the " << frames_ << " frames before it are" << where << "\n";
    return false;
  }
  if (ended_short) {
    std::cerr << tool << ": error: " << early << "; the " << frames_ << " frames before it are" << where << "\n";
    return false;
  }
  return true;
}

}  // namespace face::tools
