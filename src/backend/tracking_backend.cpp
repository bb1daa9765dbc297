#include "backend/tracking_backend.h"

#include <stdexcept>

namespace face {

void TrackingBackend::replace_stream(int stream, const TrainedFace&) {
  throw std::logic_error("the " + name() + " backend cannot retrain stream " + std::to_string(stream));
}

}  // namespace face
