#include "backend/tracking_backend.h"

#include <stdexcept>
#include <string>

namespace face {

void TrackingBackend::replace_stream(int stream, const TrainedFace&) {
  throw std::logic_error("the " + name() + " backend cannot retrain stream " + std::to_string(stream));
}

const LinearStage& solved_stage(const TrainedFace& face, StageModel which) {
  const LinearStage& stage = face.stages.at(static_cast<std::size_t>(which.stage));
  if (which.refinement && !stage.has_refinement())
    throw std::invalid_argument("stage " + std::to_string(which.stage) + " of this stream has no refinement");
  return stage;
}

}  // namespace face
