#include "sfi/sfi_sampler.h"

#include <stdexcept>

namespace face {

std::shared_ptr<const SfiLayouts> SfiLayouts::build(const CandideModel& model) {
  auto out = std::make_shared<SfiLayouts>();
  for (int k = 0; k < kSfiKindCount; ++k) out->layout[k] = build_sfi_layout(model, paper_sfi_spec(SfiKind(k)));
  return out;
}

GreyView grey_view(const cv::Mat& grey) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("the tracker needs 8-bit grey frames");
  return {grey.data, grey.cols, grey.rows, static_cast<std::ptrdiff_t>(grey.step)};
}

void patch_maps_at(const FaceGeometry& geometry, const Camera& camera, const State& b,
                   const SfiLayout& layout, PatchMaps& maps) {
  thread_local std::vector<Vec3> in_camera;
  geometry.vertices_in_camera(b, in_camera);
  compute_patch_maps(layout, in_camera, camera, maps);
}

}  // namespace face
