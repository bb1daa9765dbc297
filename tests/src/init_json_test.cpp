// The INIT.json reader against hand-written documents: what it accepts, and
// that every malformed one is reported with the key at fault.
#include "io/init_json.h"

#include <gtest/gtest.h>

#include <string>

namespace face {
namespace {

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_init_json(text, "init.json");
    FAIL() << "no error for " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(InitJson, ReadsEveryKey) {
  std::string points = "[";
  for (int k = 0; k < 68; ++k) points += (k ? "," : "") + std::string("[") + std::to_string(k) + ", 2.5]";
  points += "]";
  const InitSpec spec = parse_init_json(
      R"({"camera": {"focal_px": 360, "cx": 179.5, "cy": 143.5},
          "pose": {"rx": 1, "ry": -2, "rz": 3, "tx": 0.1, "ty": -0.2, "tz": 6},
          "shape_units": [0,0,0,0,0,0,0,0,0,0,0,0,0,0.5],
          "animation_units": {"jaw_drop": 0.25, "eyes_closed": 1},
          "landmarks68": )" + points + "}",
      "init.json");
  ASSERT_TRUE(spec.camera && spec.pose && spec.shape_units && spec.landmarks68);
  EXPECT_EQ(spec.camera->focal_px, 360.0f);
  EXPECT_EQ(spec.pose->ry, -2.0f);
  EXPECT_EQ(spec.pose->tz, 6.0f);
  EXPECT_EQ((*spec.shape_units)[13], 0.5f);
  EXPECT_EQ(spec.animation_units[kJawDrop - kPoseSize], 0.25f);
  EXPECT_EQ(spec.animation_units[kEyesClosed - kPoseSize], 1.0f);
  EXPECT_FALSE(spec.animation_units[0]);
  EXPECT_EQ((*spec.landmarks68)[67], Eigen::Vector2f(67, 2.5f));
  EXPECT_FALSE(spec.vertices_2d);
}

TEST(InitJson, RejectsMalformedDocuments) {
  expect_error("{ not json", "not valid JSON");
  expect_error("[1, 2]", "must hold a JSON object");
  expect_error(R"({"pose": {"rx": "ten", "tz": 5}})", "'pose.rx' must be a number");
  expect_error(R"({"pose": {"tz": -1}})", "'pose.tz' must be positive");
  expect_error(R"({"pose": {"yaw": 1, "tz": 5}})", "'pose.yaw' is not a pose field");
  expect_error(R"({"camera": {"focal_px": 0, "cx": 1, "cy": 1}})", "'camera.focal_px' must be positive");
  expect_error(R"({"camera": {"focal_px": 300}})", "'camera' needs focal_px, cx and cy");
  expect_error(R"({"shape_units": [1, 2]})", "'shape_units' must be an array of 14 numbers");
  expect_error(R"({"animation_units": {"smile": 1}})", "'animation_units.smile' is not one of the nine");
  expect_error(R"({"vertices_2d": [[1, 2]]})", "'vertices_2d' must be an array of 113");
  expect_error(R"({"landmarks68": 5})", "'landmarks68' must be an array of 68");
  // Found by fuzzing: numbers JSON allows but float cannot hold.
  expect_error(R"({"pose": {"tz": 1e400}})", "not valid JSON");
  expect_error(R"({"pose": {"tz": 1e300}})", "'pose.tz' is beyond float range");
}

TEST(InitJson, SeveralFacesInOneDocumentKeepTheirOrder) {
  const auto faces = parse_init_faces(R"({"faces": [{"pose": {"tx": -1, "tz": 6}}, {"pose": {"tx": 2, "tz": 7}}]})", "f.json");
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_FLOAT_EQ(faces[0].pose->tx, -1.0f);
  EXPECT_FLOAT_EQ(faces[1].pose->tz, 7.0f);
  // A plain INIT.json is one face.
  EXPECT_EQ(parse_init_faces(R"({"pose": {"tz": 5}})", "one.json").size(), 1u);
  auto message_of = [](const std::string& text) {
    try {
      parse_init_faces(text, "f.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message_of(R"({"faces": []})").find("non-empty array"), std::string::npos);
  EXPECT_NE(message_of(R"({"faces": [{}], "pose": {"tz": 5}})").find("every key belongs inside a face"), std::string::npos);
  EXPECT_NE(message_of(R"({"faces": [{}, {"pose": {"tz": -1}}]})").find("f.json: faces[1]: 'pose.tz' must be positive"),
            std::string::npos)
      << message_of(R"({"faces": [{}, {"pose": {"tz": -1}}]})");
}

}  // namespace
}  // namespace face
