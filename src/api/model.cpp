#include "cca_tracker/model.h"

#include "api/errors.h"
#include "api/model_data.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"

namespace cca_tracker {

Model::Model(const std::string& path)
    : data_(detail::translate_errors([&] {
        auto data = std::make_shared<detail::ModelData>();
        data->path = face::locate_model(path).string();
        data->model = face::load_wfm(data->path);
        data->layouts = face::SfiLayouts::build(data->model);
        return std::shared_ptr<const detail::ModelData>(std::move(data));
      })) {}

const std::string& Model::path() const { return data_->path; }

int Model::vertex_count() const { return data_->model.vertex_count(); }

std::vector<std::array<int, 3>> Model::triangles() const { return data_->model.triangles; }

}  // namespace cca_tracker
