#include "cca_tracker/start.h"

#include <utility>

namespace cca_tracker {

Start::Start(Kind kind, std::string text, std::vector<Point2> points)
    : kind_(kind), text_(std::move(text)), points_(std::move(points)) {}

Start Start::automatic() { return {Kind::kAuto, {}, {}}; }
Start Start::init_file(std::string path) { return {Kind::kInitFile, std::move(path), {}}; }
Start Start::init_json(std::string text) { return {Kind::kInitJson, std::move(text), {}}; }
Start Start::landmarks68(std::vector<Point2> points) { return {Kind::kLandmarks68, {}, std::move(points)}; }
Start Start::vertices(std::vector<Point2> points) { return {Kind::kVertices, {}, std::move(points)}; }
Start Start::parse(const std::string& init) { return init == "auto" ? automatic() : init_file(init); }

}  // namespace cca_tracker
