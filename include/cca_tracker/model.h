#pragma once
// The Candide-3 face model (candide3.wfm). The file has no licence grant for
// redistribution and is not shipped: pass its path, or let the locator find
// it ($CCA_CANDIDE_MODEL, then ../shared/data beside the source tree this
// library was built from, then <prefix>/share/cca-tracker/candide3.wfm).

#include "cca_tracker/export.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace cca_tracker {

namespace detail {
struct ModelData;
}

// A loaded model; copies share it (cheap, immutable, safe across threads).
class CCA_TRACKER_API Model {
 public:
  // Throws Error when the file is missing or malformed, or (empty path) when
  // the locator finds none; the message says where it looked.
  explicit Model(const std::string& path = "");

  const std::string& path() const;  // the file it was read from
  int vertex_count() const;         // 113 for Candide-3
  // The mesh's triangles as vertex indices (for drawing FrameResult::vertices).
  std::vector<std::array<int, 3>> triangles() const;

  const detail::ModelData& data() const { return *data_; }  // for the library itself

 private:
  std::shared_ptr<const detail::ModelData> data_;
};

}  // namespace cca_tracker
