// What ccatrack attaches to each buffer: one GstVideoRegionOfInterestMeta of
// type "face" (id 0) whose box holds every vertex, with a "cca-track"
// parameter structure carrying the same numbers as the element's own JSON
// lines, which gst_test compares with cca-track. The plugin is loaded from
// the build tree; the video is cca-synth's, as raw grey AVI.
#include <gst/gst.h>
#include <gst/video/gstvideometa.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct FaceOnBuffer {
  int rois = 0;
  std::string type;
  int id = -1;
  guint x = 0, y = 0, w = 0, h = 0;
  GstStructure* params = nullptr;  // owned copy
};

void on_handoff(GstElement*, GstBuffer* buffer, GstPad*, gpointer data) {
  auto& faces = *static_cast<std::vector<FaceOnBuffer>*>(data);
  FaceOnBuffer face;
  gpointer state = nullptr;
  while (GstMeta* meta = gst_buffer_iterate_meta_filtered(buffer, &state, GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) {
    const auto* roi = reinterpret_cast<GstVideoRegionOfInterestMeta*>(meta);
    ++face.rois;
    face.type = g_quark_to_string(roi->roi_type);
    face.id = roi->id;
    face.x = roi->x, face.y = roi->y, face.w = roi->w, face.h = roi->h;
    if (const GstStructure* s = gst_video_region_of_interest_meta_get_param(
            const_cast<GstVideoRegionOfInterestMeta*>(roi), "cca-track"))
      face.params = gst_structure_copy(s);
  }
  faces.push_back(face);
}

void run(const std::string& command) {
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

double field(const GstStructure* s, const std::string& name) {
  double value = 0;
  EXPECT_TRUE(gst_structure_get_double(s, name.c_str(), &value)) << name;
  return value;
}

TEST(FaceMeta, EveryBufferCarriesItsFaceWithTheJsonLinesNumbers) {
  const fs::path dir = fs::temp_directory_path() / ("ccatrack-meta-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  run(std::string(CCA_SYNTH_EXE) + " --out " + dir.string() + " --frames 10 --seed 5 --width 240 --height 192 --face-px 80 > /dev/null 2>&1");
  const fs::path video = dir / "grey.avi", lines_path = dir / "track.jsonl";
  run(std::string(FFMPEG_EXE) + " -v error -i " + (dir / "video.mp4").string() +
      " -c:v rawvideo -pix_fmt gray -vtag Y800 " + video.string());

  gst_init(nullptr, nullptr);
  GError* error = nullptr;
  GstPlugin* plugin = gst_plugin_load_file(CCA_GST_PLUGIN_FILE, &error);
  ASSERT_NE(plugin, nullptr) << (error ? error->message : "");
  gst_object_unref(plugin);
  const std::string description = "filesrc location=" + video.string() +
                                  " ! decodebin ! videoconvert ! video/x-raw,format=GRAY8 ! ccatrack backend=cpu init=" +
                                  (dir / "init.json").string() + " location=" + lines_path.string() +
                                  " ! fakesink name=sink signal-handoffs=true";
  GstElement* pipeline = gst_parse_launch(description.c_str(), &error);
  ASSERT_NE(pipeline, nullptr) << (error ? error->message : "");
  std::vector<FaceOnBuffer> faces;
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  g_signal_connect(sink, "handoff", G_CALLBACK(on_handoff), &faces);
  gst_object_unref(sink);
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  GstBus* bus = gst_element_get_bus(pipeline);
  GstMessage* message = gst_bus_timed_pop_filtered(bus, 120 * GST_SECOND,
                                                   static_cast<GstMessageType>(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  ASSERT_NE(message, nullptr) << "no end of stream in 120 s";
  EXPECT_EQ(GST_MESSAGE_TYPE(message), GST_MESSAGE_EOS);
  gst_message_unref(message);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pipeline);

  std::ifstream in(lines_path);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 10u);
  ASSERT_EQ(faces.size(), lines.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    const FaceOnBuffer& face = faces[f];
    const nlohmann::json& line = lines[f];
    ASSERT_EQ(face.rois, 1) << "frame " << f;
    EXPECT_EQ(face.type, "face");
    EXPECT_EQ(face.id, 0);
    ASSERT_NE(face.params, nullptr);
    int frame = -1, face_id = -1;
    gboolean success = FALSE;
    EXPECT_TRUE(gst_structure_get_int(face.params, "frame", &frame));
    EXPECT_TRUE(gst_structure_get_int(face.params, "face", &face_id));
    EXPECT_TRUE(gst_structure_get_boolean(face.params, "success", &success));
    EXPECT_EQ(frame, line.at("frame").get<int>());
    EXPECT_EQ(face_id, 0);
    EXPECT_EQ(success != FALSE, line.at("success").get<int>() != 0);
    for (const char* name : {"confidence", "pose_Rx", "pose_Ry", "pose_Rz", "pose_Tx", "pose_Ty", "pose_Tz",
                             "upper_lip_raiser", "jaw_drop", "mouth_stretch", "lip_corner_depressor", "brow_lowerer",
                             "outer_brow_raiser", "eyes_closed", "yaw_left_eyeball", "yaw_right_eyeball"})
      EXPECT_EQ(static_cast<float>(field(face.params, name)), line.at(name).get<float>()) << name << " frame " << f;
    EXPECT_NEAR(field(face.params, "timestamp"), line.at("timestamp").get<double>(), 1e-9);
    // The box holds every vertex (whole pixels around them) and is not much larger.
    float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
    for (size_t v = 0; v < line.at("x").size(); ++v) {
      const float x = line.at("x")[v].get<float>(), y = line.at("y")[v].get<float>();
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    EXPECT_LE(face.x, x0);
    EXPECT_LE(face.y, y0);
    EXPECT_GE(face.x + face.w, x1);
    EXPECT_GE(face.y + face.h, y1);
    EXPECT_LE(face.w, x1 - x0 + 3);
    EXPECT_LE(face.h, y1 - y0 + 3);
    gst_structure_free(face.params);
  }
  fs::remove_all(dir);
}

}  // namespace
