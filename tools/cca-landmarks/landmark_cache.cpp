#include "landmark_cache.h"

#include "io/atomic_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace face {
namespace {

constexpr int kPoints = 68;

std::string header() {
  std::string h = "frame,found";
  for (const char axis : {'x', 'y'})
    for (int k = 0; k < kPoints; ++k) h += std::string(",l") + axis + "_" + std::to_string(k);
  return h;
}

}  // namespace

void write_landmark_cache(const std::filesystem::path& path, const std::vector<Landmarks68>& frames) {
  AtomicTextFile file(path);
  std::ostream& out = file.stream();
  out << header() << "\n";
  for (size_t f = 0; f < frames.size(); ++f) {
    out << f << "," << (frames[f] ? 1 : 0);
    for (int axis = 0; axis < 2; ++axis)
      for (int k = 0; k < kPoints; ++k) {
        out << ",";
        if (frames[f]) out << (*frames[f])[static_cast<size_t>(k)][axis];
      }
    out << "\n";
  }
  file.commit();
}

std::vector<Landmarks68> read_landmark_cache(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open landmark file '" + path.string() + "'");
  std::string line;
  if (!std::getline(in, line) || line != header())
    throw std::runtime_error(path.string() + ": not a landmark file written by cca-landmarks --save-landmarks");
  std::vector<Landmarks68> frames;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    const std::string where = path.string() + ":" + std::to_string(line_number) + ": ";
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (cells.size() != 2 + 2 * kPoints)
      throw std::runtime_error(where + std::to_string(cells.size()) + " cells, expected " + std::to_string(2 + 2 * kPoints));
    if (cells[0] != std::to_string(frames.size())) throw std::runtime_error(where + "frames out of order");
    if (cells[1] != "0" && cells[1] != "1") throw std::runtime_error(where + "found must be 0 or 1");
    if (cells[1] == "0") {
      frames.emplace_back();
      continue;
    }
    std::vector<Eigen::Vector2f> points(kPoints);
    try {
      for (int axis = 0; axis < 2; ++axis)
        for (int k = 0; k < kPoints; ++k) {
          size_t used = 0;
          const std::string& cell = cells[static_cast<size_t>(2 + axis * kPoints + k)];
          points[static_cast<size_t>(k)][axis] = std::stof(cell, &used);
          if (used != cell.size()) throw std::invalid_argument(cell);
        }
    } catch (const std::exception&) {
      throw std::runtime_error(where + "a landmark coordinate is not a number");
    }
    frames.emplace_back(std::move(points));
  }
  return frames;
}

}  // namespace face
