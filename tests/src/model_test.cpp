// The .wfm reader and the deformation, against facts read off the file by hand
// (../shared/data/CANDIDE3-SOURCE.md) and hand-made malformed files.
#include "model/face_geometry.h"
#include "model/mesh_orientation.h"
#include "model/wfm_parser.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace face {
namespace {

using testing::candide;

std::string model_text() {
  std::ifstream in(testing::model_path(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text with its n-th line (1-based) replaced.
std::string with_line(const std::string& text, int n, const std::string& replacement) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  for (int k = 1; std::getline(in, line); ++k) out << (k == n ? replacement : line) << '\n';
  return out.str();
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_wfm(text, "bad.wfm");
    FAIL() << "no error; expected one mentioning '" << fragment << "'";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.wfm:", 0), 0u) << e.what();
  }
}

TEST(WfmParser, CountsMatchTheFile) {
  const CandideModel& m = candide();
  EXPECT_EQ(m.vertex_count(), 113);
  EXPECT_EQ(m.triangle_count(), 184);
  EXPECT_EQ(m.animation_units.size(), 65u);
  EXPECT_EQ(m.shape_units.size(), 14u);
}

TEST(WfmParser, SampleValuesMatchTheFile) {
  const CandideModel& m = candide();
  EXPECT_TRUE(m.vertices[0].isApprox(Vec3(0.0f, 1.061f, -0.371f)));
  EXPECT_TRUE(m.vertices[5].isApprox(Vec3(0.0f, -0.222f, 0.210f)));  // nose tip
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 11, 1}));
  EXPECT_EQ(m.triangles[183], (std::array<int, 3>{107, 23, 72}));
  const DeformationUnit& jaw = m.animation_units[1];
  EXPECT_NE(jaw.name.find("Jaw drop"), std::string::npos);
  ASSERT_EQ(jaw.vertex.size(), 12u);
  EXPECT_EQ(jaw.vertex[2], 9);
  EXPECT_TRUE(jaw.delta[2].isApprox(Vec3(0.0f, -0.26f, -0.1f)));
  EXPECT_NE(m.animation_units[31].name.find("yaw_l_eyeball"), std::string::npos);
  EXPECT_NE(m.animation_units[32].name.find("yaw_r_eyeball"), std::string::npos);
  EXPECT_NE(m.shape_units[13].name.find("Chin width"), std::string::npos);
}

TEST(WfmParser, MalformedFilesNameTheLine) {
  const std::string text = model_text();
  expect_error(text.substr(0, text.find("# FACE LIST")), "missing section '# FACE LIST'");
  expect_error(text.substr(0, text.find("0.174000    0.800000")), "expected 'x y z' for vertex 1");
  expect_error(with_line(text, 41, "0.1 abc 0.2"), ":41: expected 'x y z' for vertex 1; 'abc' is not a number");
  expect_error(with_line(text, 41, "0.1 0.2"), ":41: expected 'x y z' for vertex 1 (3 numbers), got 2");
  expect_error(with_line(text, 156, "0 11 113"), ":156: triangle 0: vertex index 113 is out of range");
  expect_error(with_line(text, 39, "999999999"), ":39: number of vertices 999999999 is out of range");
  expect_error(with_line(text, 39, "-3"), ":39: number of vertices -3 is out of range");
  // Found by fuzzing: an index beyond long's range, and a delta beyond float's.
  expect_error(with_line(text, 346, "2.9e109 0 0 0"), ":346: animation unit 0: vertex index 2.9e109 is out of range");
  expect_error(with_line(text, 346, "7 0 1e300 0"), ":346: animation unit 0: displacement is beyond float range");
  expect_error(text.substr(0, text.find("# END OF FILE")), "missing section '# END OF FILE'");
  expect_error(text.substr(0, text.find("# SHAPE UNITS LIST")), "missing section '# SHAPE UNITS LIST'");
  expect_error("", "missing section '# VERTEX LIST'");
}

TEST(WfmParser, MissingFileIsReported) {
  EXPECT_THROW(load_wfm("/nonexistent/candide3.wfm"), ModelError);
}

TEST(FaceGeometry, AnimationUnitsMoveTheirVertices) {
  const CandideModel& m = candide();
  const FaceGeometry geometry(m, {});
  State b = State::Zero();
  b[kJawDrop] = 0.5f;
  std::vector<Vec3> moved;
  geometry.vertices_in_model(b, moved);
  EXPECT_TRUE(moved[9].isApprox(m.vertices[9] + 0.5f * Vec3(0.0f, -0.26f, -0.1f)));
  EXPECT_TRUE(moved[0].isApprox(m.vertices[0]));  // the jaw does not move the forehead
  b = State::Zero();
  b[kYawLeftEyeball] = 0.04f;  // a whole model unit of x per unit value
  geometry.vertices_in_model(b, moved);
  EXPECT_NEAR(moved[67].x() - m.vertices[67].x(), 0.04f, 1e-6f);
}

TEST(FaceGeometry, ShapeUnitsReshape) {
  const CandideModel& m = candide();
  std::vector<float> shape(14, 0.0f);
  shape[0] = 0.3f;
  const FaceGeometry geometry(m, shape);
  std::vector<Vec3> v;
  geometry.vertices_in_model(State::Zero(), v);
  const DeformationUnit& unit = m.shape_units[0];
  EXPECT_TRUE(v[unit.vertex[0]].isApprox(m.vertices[unit.vertex[0]] + 0.3f * unit.delta[0]));
  EXPECT_NEAR(FaceGeometry(m, {}).face_width(), 1.22f, 1e-4f);
}

TEST(MeshOrientation, FrontalTrianglesFaceTheViewer) {
  const CandideModel& m = candide();
  int facing_forward = 0;
  for (const auto& t : outward_triangles(m)) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    facing_forward += n.z() > 0.0f;
  }
  // A face mask: nearly every outward normal has a +z (out of the face) part.
  EXPECT_GE(facing_forward, 170);
}

}  // namespace
}  // namespace face
