#include "model/wfm_parser.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace face {
namespace {

// Upper bound on any count: far above Candide's sizes, low enough that a corrupt
// count cannot make us reserve gigabytes.
constexpr long kMaxCount = 100000;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

struct Line {
  int number;  // 1-based line number in the file
  std::string_view text;  // trimmed
  bool is_comment() const { return !text.empty() && text.front() == '#'; }
  std::string_view comment_body() const { return trim(text.substr(1)); }
};

class Reader {
 public:
  Reader(std::string_view text, std::string source) : source_(std::move(source)) {
    int number = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
      const size_t end = std::min(text.find('\n', pos), text.size());
      ++number;
      const std::string_view t = trim(text.substr(pos, end - pos));
      if (!t.empty()) lines_.push_back({number, t});
      if (end == text.size()) break;
      pos = end + 1;
    }
  }

  [[noreturn]] void fail(const Line* at, const std::string& what) const {
    std::ostringstream msg;
    msg << source_ << ":";
    if (at) msg << at->number << ": ";
    else msg << " end of file: ";
    msg << what;
    throw ModelError(msg.str());
  }

  const Line* peek() const { return next_ < lines_.size() ? &lines_[next_] : nullptr; }
  const Line& take(const std::string& expected) {
    const Line* line = peek();
    if (!line) fail(nullptr, "file ends early; expected " + expected);
    ++next_;
    return *line;
  }

  // Skips comment lines until the header "# <name>" (case-sensitive, trailing ':' optional).
  void expect_section(std::string_view name) {
    while (const Line* line = peek()) {
      if (!line->is_comment()) fail(line, "expected section header '# " + std::string(name) +
                                              "', got '" + std::string(line->text) + "'");
      ++next_;
      std::string_view body = line->comment_body();
      if (!body.empty() && body.back() == ':') body.remove_suffix(1);
      if (trim(body) == name) return;
    }
    fail(nullptr, "missing section '# " + std::string(name) + "'");
  }

  // A data line (not a comment) holding exactly `count` numbers.
  template <typename T>
  std::vector<T> numbers(size_t count, const std::string& what) {
    const Line& line = take(what);
    if (line.is_comment())
      fail(&line, "expected " + what + ", got comment '" + std::string(line.text) + "'");
    std::vector<T> out;
    std::string_view rest = line.text;
    while (!(rest = trim(rest)).empty()) {
      const size_t len = std::min(rest.find_first_of(" \t"), rest.size());
      const std::string_view token = rest.substr(0, len);
      T value{};
      const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
      if (ec != std::errc() || ptr != token.data() + token.size())
        fail(&line, "expected " + what + "; '" + std::string(token) + "' is not a number");
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(value)) fail(&line, "expected " + what + "; '" + std::string(token) + "' is not finite");
      }
      out.push_back(value);
      rest.remove_prefix(len);
    }
    if (out.size() != count)
      fail(&line, "expected " + what + " (" + std::to_string(count) + " numbers), got " +
                      std::to_string(out.size()) + ": '" + std::string(line.text) + "'");
    return out;
  }

  int count(const std::string& what) {
    const Line& line = take(what);
    const long value = numbers_on(line, what);
    if (value < 0 || value > kMaxCount)
      fail(&line, what + " " + std::to_string(value) + " is out of range (0.." + std::to_string(kMaxCount) + ")");
    return static_cast<int>(value);
  }

  std::vector<std::string_view> comments() {
    std::vector<std::string_view> out;
    while (const Line* line = peek()) {
      if (!line->is_comment()) break;
      out.push_back(line->comment_body());
      ++next_;
    }
    return out;
  }

  int vertex_index(long value, int vertex_count, const Line& line, const std::string& what) const {
    if (value < 0 || value >= vertex_count)
      fail(&line, what + ": vertex index " + std::to_string(value) + " is out of range (0.." +
                      std::to_string(vertex_count - 1) + ")");
    return static_cast<int>(value);
  }
  const Line& last() const { return lines_[next_ - 1]; }

 private:
  long numbers_on(const Line& line, const std::string& what) const {
    long value = 0;
    const auto [ptr, ec] = std::from_chars(line.text.data(), line.text.data() + line.text.size(), value);
    if (ec != std::errc() || ptr != line.text.data() + line.text.size())
      fail(&line, "expected " + what + " (one integer), got '" + std::string(line.text) + "'");
    return value;
  }

  std::string source_;
  std::vector<Line> lines_;
  size_t next_ = 0;
};

std::vector<DeformationUnit> read_units(Reader& in, int vertex_count, const std::string& kind) {
  const int unit_count = in.count("number of " + kind + "s");
  std::vector<DeformationUnit> units(unit_count);
  for (int u = 0; u < unit_count; ++u) {
    const std::string label = kind + " " + std::to_string(u);
    const auto names = in.comments();
    if (names.empty()) in.fail(in.peek(), "expected a comment naming " + label);
    DeformationUnit& unit = units[u];
    unit.name = std::string(names.front());
    const int moved = in.count("number of vertices moved by " + label);
    if (moved > vertex_count)
      in.fail(&in.last(), label + " moves " + std::to_string(moved) + " vertices; the model has " +
                              std::to_string(vertex_count));
    for (int k = 0; k < moved; ++k) {
      const auto v = in.numbers<double>(4, "'vertex dx dy dz' for " + label);
      if (v[0] != std::floor(v[0])) in.fail(&in.last(), label + ": vertex index is not an integer");
      // Range-check before the cast: a double beyond long's range is UB to convert.
      if (!(v[0] >= 0 && v[0] < vertex_count))
        in.fail(&in.last(), label + ": vertex index " + std::string(in.last().text.substr(0, in.last().text.find_first_of(" \t"))) +
                                " is out of range (0.." + std::to_string(vertex_count - 1) + ")");
      unit.vertex.push_back(static_cast<int>(v[0]));
      const Vec3 delta(static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3]));
      if (!delta.allFinite()) in.fail(&in.last(), label + ": displacement is beyond float range");
      unit.delta.push_back(delta);
    }
  }
  return units;
}

void skip_index_value_pairs(Reader& in, const std::string& what) {
  const int n = in.count("number of " + what);
  for (int k = 0; k < n; ++k) in.numbers<double>(2, "'index value' for " + what);
}

}  // namespace

CandideModel parse_wfm(std::string_view text, const std::string& source_name) {
  Reader in(text, source_name);
  CandideModel model;

  in.expect_section("VERTEX LIST");
  const int vertex_count = in.count("number of vertices");
  if (vertex_count < 3) in.fail(&in.last(), "a model needs at least 3 vertices");
  for (int v = 0; v < vertex_count; ++v) {
    const auto p = in.numbers<float>(3, "'x y z' for vertex " + std::to_string(v));
    model.vertices.emplace_back(p[0], p[1], p[2]);
  }

  in.expect_section("FACE LIST");
  const int triangle_count = in.count("number of triangles");
  for (int t = 0; t < triangle_count; ++t) {
    const std::string what = "triangle " + std::to_string(t);
    const auto idx = in.numbers<long>(3, "three vertex indices for " + what);
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) tri[k] = in.vertex_index(idx[k], vertex_count, in.last(), what);
    model.triangles.push_back(tri);
  }

  in.expect_section("ANIMATION UNITS LIST");
  model.animation_units = read_units(in, vertex_count, "animation unit");
  in.expect_section("SHAPE UNITS LIST");
  model.shape_units = read_units(in, vertex_count, "shape unit");

  // The remaining sections carry no data this tracker uses; they are checked so
  // that a truncated file is reported rather than silently accepted.
  in.expect_section("ANIMATION PARAMETERS");
  skip_index_value_pairs(in, "animation parameters");
  in.expect_section("SHAPE PARAMETERS");
  skip_index_value_pairs(in, "shape parameters");
  in.expect_section("TEXTURE");
  const int textured = in.count("number of texture coordinates");
  for (int k = 0; k < textured; ++k) in.numbers<double>(3, "'vertex u v' texture coordinate");
  if (textured > 0) in.take("texture file name");
  in.expect_section("GLOBAL MOTION");
  for (const char* what : {"rotation 'rx ry rz'", "scale 'sx sy sz'", "translation 'tx ty tz'"})
    in.numbers<double>(3, std::string("global ") + what);
  in.expect_section("END OF FILE");
  return model;
}

CandideModel load_wfm(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ModelError(path.string() + ": cannot open the model file");
  std::ostringstream bytes;
  bytes << file.rdbuf();
  if (file.bad()) throw ModelError(path.string() + ": read error");
  const std::string text = bytes.str();
  if (text.empty()) throw ModelError(path.string() + ": the model file is empty");
  return parse_wfm(text, path.string());
}

}  // namespace face
