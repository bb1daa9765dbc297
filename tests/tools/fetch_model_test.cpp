// scripts/fetch_model.sh, the first step of scripts/setup.sh, in a fake source
// tree with no ../shared beside it and $CCA_CANDIDE_URL pointing at local
// files: the right bytes are kept as data/candide3.wfm, wrong bytes or a
// failed download leave nothing in data/ and say in one line where to get the
// model, and a model already in place is never replaced.
#include "../src/test_data.h"
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <iterator>

namespace face {
namespace {

namespace fs = std::filesystem;
using testing::ToolRun;

class FetchModel : public testing::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    fs::create_directories(dir_ / "tree" / "scripts");
    fs::copy_file(CCA_FETCH_MODEL_SCRIPT, dir_ / "tree" / "scripts" / "fetch_model.sh");
  }
  // The script of the fake tree, downloading from `url`.
  ToolRun fetch(const std::string& url) const {
    return run("env", "CCA_CANDIDE_URL='" + url + "' bash '" + path("tree/scripts/fetch_model.sh") + "'");
  }
  void write(const std::string& name, const std::string& text) const {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  std::string file_url(const std::string& name) const { return "file://" + path(name); }
  // Failed: non-zero, one error line (the last) saying `what` and where to get
  // the model, and nothing in the tree's data/.
  void expect_clean_failure(const ToolRun& r, const std::string& what) const {
    EXPECT_NE(r.status, 0) << r.err;
    const std::size_t at = r.err.find("setup: error: ");
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n', at), r.err.size() - 1) << "one error line, the last:\n" << r.err;
    EXPECT_NE(r.err.find(what, at), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("jorticus/face-replace", at), std::string::npos) << "where to get it:\n" << r.err;
    EXPECT_NE(r.err.find("put it in data/candide3.wfm", at), std::string::npos) << "where to put it:\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "tree" / "data")) << "left something in data/";
  }
};

TEST_F(FetchModel, TheRightBytesAreKept) {
  const ToolRun r = fetch("file://" + testing::model_path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "tree" / "data" / "candide3.wfm"), slurp(testing::model_path()));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "tree" / "data"), fs::directory_iterator()), 1)
      << "only candide3.wfm in data/";
  EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
}

TEST_F(FetchModel, WrongBytesAreNotKept) {
  // The real model with one character changed: the checksum, not the format, decides.
  std::string text = slurp(testing::model_path());
  text[text.find("0.0")] = '1';
  write("wrong.wfm", text);
  expect_clean_failure(fetch(file_url("wrong.wfm")),
                       "does not have SHA-256 1c45d6cb16856058bacfb5a67474f2263ee906290b42ed306c8957576da13aba");
}

TEST_F(FetchModel, AFailedDownloadStopsAtOnceAndSaysWhereToGetIt) {
  const auto start = std::chrono::steady_clock::now();
  const ToolRun r = fetch(file_url("not-there.wfm"));
  expect_clean_failure(r, "could not download candide3.wfm from " + file_url("not-there.wfm"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST_F(FetchModel, AModelInDataIsLeftAlone) {
  write("tree/data/candide3.wfm", "# my own copy\n");
  const ToolRun r = fetch(file_url("not-there.wfm"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "tree" / "data" / "candide3.wfm"), "# my own copy\n");
}

TEST_F(FetchModel, AModelInSharedDataMeansNoDownload) {
  write("shared/data/candide3.wfm", "# the shared copy\n");
  const ToolRun r = fetch(file_url("not-there.wfm"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "tree" / "data")) << r.err;
}

}  // namespace
}  // namespace face
