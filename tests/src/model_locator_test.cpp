// Where the tools find candide3.wfm: in a fake source tree (no ../shared
// beside it), data/candide3.wfm is found, ../shared/data wins over it when both
// exist, $CCA_CANDIDE_MODEL wins over both, and with none the error says where
// it looked and how to get the model.
#include "model/model_locator.h"
#include "scoped_env.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace face {
namespace {

namespace fs = std::filesystem;

class ModelLocator : public ::testing::Test {
 protected:
  void SetUp() override {
    top_ = fs::temp_directory_path() / ("cca_locator_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(top_);
    fs::create_directories(top_ / "tree");
    roots_ = {top_ / "tree", top_ / "install" / "share" / "cca-tracker"};
  }
  void TearDown() override { fs::remove_all(top_); }

  fs::path put(const fs::path& relative) const {
    const fs::path p = top_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "# Candide-3.1.6\n";
    return p;
  }
  static bool same(const fs::path& a, const fs::path& b) { return fs::equivalent(a, b); }

  testing::ScopedEnv no_env_{"CCA_CANDIDE_MODEL", ""};
  fs::path top_;
  ModelSearchRoots roots_;
};

TEST_F(ModelLocator, FindsDataInTheSourceTreeWithoutShared) {
  const fs::path in_data = put("tree/data/candide3.wfm");
  ASSERT_FALSE(fs::exists(top_ / "shared"));
  EXPECT_TRUE(same(locate_model("", roots_), in_data));
}

TEST_F(ModelLocator, SharedDataComesBeforeTheSourceTreesData) {
  put("tree/data/candide3.wfm");
  const fs::path shared = put("shared/data/candide3.wfm");
  EXPECT_TRUE(same(locate_model("", roots_), shared));
}

TEST_F(ModelLocator, TheEnvironmentAndTheCommandLineComeFirst) {
  put("tree/data/candide3.wfm");
  const fs::path from_env = put("elsewhere/env.wfm"), given = put("elsewhere/given.wfm");
  const testing::ScopedEnv env("CCA_CANDIDE_MODEL", from_env.c_str());
  EXPECT_TRUE(same(locate_model("", roots_), from_env));
  EXPECT_TRUE(same(locate_model(given.string(), roots_), given));
}

TEST_F(ModelLocator, TheInstalledCopyIsTheLastResort) {
  const fs::path installed = put("install/share/cca-tracker/candide3.wfm");
  EXPECT_TRUE(same(locate_model("", roots_), installed));
  const fs::path in_data = put("tree/data/candide3.wfm");
  EXPECT_TRUE(same(locate_model("", roots_), in_data));
}

TEST_F(ModelLocator, NoModelSaysWhereItLookedAndHowToGetIt) {
  try {
    locate_model("", roots_);
    FAIL() << "found a model in an empty tree";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((top_ / "tree" / "data" / "candide3.wfm").string()), std::string::npos) << what;
    EXPECT_NE(what.find("shared/data/candide3.wfm"), std::string::npos) << what;
    EXPECT_NE(what.find("scripts/setup.sh"), std::string::npos) << what;
    EXPECT_NE(what.find("--model"), std::string::npos) << what;
  }
}

TEST_F(ModelLocator, AMissingGivenPathIsAnErrorNotASearch) {
  put("tree/data/candide3.wfm");
  EXPECT_THROW(locate_model((top_ / "nope.wfm").string(), roots_), std::runtime_error);
}

TEST(ModelLocatorDefaults, SearchesFromThisSourceTree) {
  const ModelSearchRoots roots = ModelSearchRoots::of_this_build();
  EXPECT_TRUE(fs::is_regular_file(roots.source_dir / "src" / "model" / "model_locator.h")) << roots.source_dir;
  const testing::ScopedEnv no_env("CCA_CANDIDE_MODEL", "");
  const auto candidates = model_candidates(roots);
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_EQ(candidates[1], roots.source_dir / "data" / "candide3.wfm");
}

}  // namespace
}  // namespace face
