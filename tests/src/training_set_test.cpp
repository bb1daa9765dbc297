// The training data of each stage (train/training_set.h) and the G fitted on
// it, on a rendered face: the AVX2 warp gives the scalar reference's training
// set exactly, and the default (fast) regression solver gives the spectral
// reference's G to float precision, predicting held-out states as well.
#include "cca/regression.h"
#include "sfi/warp_avx2.h"
#include "synth/background.h"
#include "synth/face_texture.h"
#include "synth/scene.h"
#include "synth/texture_space.h"
#include "test_data.h"
#include "sfi/sfi_sampler.h"
#include "train/region_visibility.h"
#include "train/trained_face.h"
#include "train/training_set.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

namespace face {
namespace {

struct Face {
  std::unique_ptr<synth::Scene> scene;
  State b0;
  cv::Mat grey;
  std::shared_ptr<const SfiLayouts> layouts;
  TrainedFace trained;  // with the default options (x_ref of every SFI)
};

const Face& rendered_face() {
  static const Face face = [] {
    const CandideModel& model = testing::candide();
    const auto space = synth::TextureSpace::for_model(model);
    Face f;
    f.scene = std::make_unique<synth::Scene>(model, std::vector<float>(model.shape_units.size(), 0.0f),
                                             synth::procedural_face_texture(model, space, 7),
                                             synth::procedural_background(cv::Size(360, 288), 7),
                                             Camera::default_for(360, 288));
    f.b0 = f.scene->rest_state(120.0f);
    cv::Mat colour;
    f.scene->render(f.b0, colour);
    cv::cvtColor(colour, f.grey, cv::COLOR_BGR2GRAY);
    f.layouts = SfiLayouts::build(model);
    f.trained = train_face(f.scene->geometry(), f.scene->camera(), f.b0, f.grey, TrackerOptions{}, *f.layouts);
    return f;
  }();
  return face;
}

std::string scientific(double value) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << value;
  return out.str();
}

StageTrainingSet training_set(int stage, const TrackerOptions& options, TrainingWarp warp = TrainingWarp::kAuto,
                              OwnRange own_range = {}) {
  const Face& f = rendered_face();
  const StageSpec spec = variant_stages(options.variant).at(stage);
  return stage_training_set(f.scene->geometry(), f.scene->camera(), f.b0, grey_view(f.grey), spec,
                            (*f.layouts)[spec.sfi], f.trained.reference[static_cast<int>(spec.sfi)], options, warp,
                            own_range);
}

TEST(TrainingSet, RowsAreTheGroupsStatesStartingAtTheTrainingFrame) {
  const TrackerOptions options;
  // Variant 3: each stage's own group, then the other two with 120 states.
  const ParamGroup own[] = {ParamGroup::kPose, ParamGroup::kLowerFace, ParamGroup::kUpperFace};
  const int own_states[] = {317, 200, 240};
  for (int stage = 0; stage < 3; ++stage) {
    const StageTrainingSet set = training_set(stage, options);
    SCOPED_TRACE(::testing::Message() << "stage " << stage);
    EXPECT_EQ(set.inputs.rows(), own_states[stage] + 2 * options.invariance_states);
    EXPECT_EQ(set.outputs.rows(), set.inputs.rows());
    // ... and the brightness rows (train/photometric.h), factored, with zero targets.
    EXPECT_EQ(set.brightness.rows(), options.photometric.augment_states);
    EXPECT_EQ(set.brightness.basis.cols(), set.inputs.cols());
    EXPECT_EQ(set.brightness.targets.cols(), set.outputs.cols());
    EXPECT_EQ(set.brightness.targets.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(set.params, group_params(own[stage]));
    EXPECT_EQ(static_cast<std::size_t>(set.outputs.cols()), set.params.size());
    EXPECT_TRUE(set.outputs.row(0).isZero(0.0));  // Δb = 0 warps to x_ref
    EXPECT_TRUE(set.inputs.row(0).isZero(0.0f));
    EXPECT_GT(set.inputs.cwiseAbs().maxCoeff(), 0.05f);
  }
}

TEST(TrainingSet, Avx2WarpGivesTheScalarTrainingSetExactly) {
  if (!avx2_warp_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  const TrackerOptions options;
  for (int stage = 0; stage < 3; ++stage) {
    const StageTrainingSet fast = training_set(stage, options, TrainingWarp::kAuto);
    const StageTrainingSet scalar = training_set(stage, options, TrainingWarp::kScalar);
    EXPECT_EQ(fast.params, scalar.params);
    EXPECT_TRUE((fast.inputs.array() == scalar.inputs.array()).all()) << "stage " << stage;
    EXPECT_TRUE((fast.outputs.array() == scalar.outputs.array()).all()) << "stage " << stage;
  }
}

TEST(TrainingSet, RejectsAReferenceOfTheWrongSize) {
  const Face& f = rendered_face();
  const StageSpec spec = variant_stages(3).at(0);
  const std::vector<float> reference(10, 0.0f);
  EXPECT_THROW(stage_training_set(f.scene->geometry(), f.scene->camera(), f.b0, grey_view(f.grey), spec,
                                  (*f.layouts)[spec.sfi], reference, TrackerOptions{}),
               std::invalid_argument);
}

// The tracker's default regression (the ridge-Cholesky solver) against the
// spectral reference (Weenink's CCA) on every stage of the default variant.
// Held-out states come from another seed's grid around the same frame.
TEST(TrainedFace, DefaultSolverGivesTheSpectralG) {
  const TrackerOptions options;
  TrackerOptions held_out = options;
  held_out.seed = 99;
  cca::RegressionOptions reference = options.regression;
  reference.solver = cca::RegressionSolver::kSpectral;
  for (int stage = 0; stage < 3; ++stage) {
    SCOPED_TRACE(::testing::Message() << "stage " << stage);
    const StageTrainingSet set = training_set(stage, options);
    const StageTrainingSet test = training_set(stage, held_out);
    ASSERT_EQ(options.regression.ResolvedSolver(set.inputs.rows() + set.brightness.rows(), set.inputs.cols()),
              cca::RegressionSolver::kRidgeCholesky);
    // The brightness rows factored for the fast solver, materialized for the spectral one.
    const cca::RegressionModel fast = cca::fit_regression(set.inputs, set.outputs, set.brightness, options.regression);
    const cca::RegressionModel exact = cca::fit_regression(set.inputs, set.outputs, set.brightness, reference);
    // G is stored in float: measured differences are a few 1e-7
    // (--gtest_output=xml:FILE records them).
    const double g_difference = (fast.G - exact.G).norm() / exact.G.norm();
    EXPECT_LT(g_difference, 1e-5);
    const Eigen::MatrixXf predicted_fast = fast.predict_rows(test.inputs);
    const Eigen::MatrixXf predicted_exact = exact.predict_rows(test.inputs);
    const double db_difference = (predicted_fast - predicted_exact).norm() / predicted_exact.norm();
    EXPECT_LT(db_difference, 1e-5);
    const double error_fast = cca::relative_prediction_error(fast, test.inputs, test.outputs);
    const double error_exact = cca::relative_prediction_error(exact, test.inputs, test.outputs);
    EXPECT_LE(error_fast, error_exact * (1 + 1e-5));
    const std::string stage_name = "stage" + std::to_string(stage);
    RecordProperty(stage_name + "_relative_G_difference", scientific(g_difference));
    RecordProperty(stage_name + "_held_out_relative_db_difference", scientific(db_difference));
    RecordProperty(stage_name + "_held_out_error_spectral", scientific(error_exact));
    RecordProperty(stage_name + "_held_out_error_fast", scientific(error_fast));
  }
}

// The refinement (TrackerOptions::refinement) against the stage's G on
// held-out states (another seed's grid): near the answer, within the
// refinement's own ranges (0.15 of the pose's, 0.5 of the animation units'),
// it predicts Δb better; over the whole training range, where it was not
// trained, worse. Measured relative errors near the answer, G against the
// refinement: 0.27 / 0.075 (pose: G overshoots there, TrackerOptions::first_step),
// 0.60 / 0.46 (mouth), 0.32 / 0.30 (eyes).
TEST(TrainedFace, RefinementPredictsSmallDisplacementsBetterThanG) {
  const TrackerOptions options;
  ASSERT_TRUE(options.refinement.enabled());
  TrackerOptions held_out = options;
  held_out.seed = 99;
  for (int stage = 0; stage < 3; ++stage) {
    SCOPED_TRACE(::testing::Message() << "stage " << stage);
    const LinearStage& trained = rendered_face().trained.stages.at(static_cast<std::size_t>(stage));
    ASSERT_TRUE(trained.has_refinement());
    const StageTrainingSet near = training_set(stage, held_out, TrainingWarp::kAuto,
                                               {options.refinement.scale, options.refinement.animation_scale});
    const StageTrainingSet whole = training_set(stage, held_out);
    const double g_near = cca::relative_prediction_error(trained.regression, near.inputs, near.outputs);
    const double refined_near = cca::relative_prediction_error(trained.refinement, near.inputs, near.outputs);
    const double g_whole = cca::relative_prediction_error(trained.regression, whole.inputs, whole.outputs);
    const double refined_whole = cca::relative_prediction_error(trained.refinement, whole.inputs, whole.outputs);
    std::printf("stage %d: near the answer G %.3f, refinement %.3f; whole range G %.3f, refinement %.3f\n", stage,
                g_near, refined_near, g_whole, refined_whole);
    EXPECT_LT(refined_near, g_near);
    if (stage == 0) {
      EXPECT_LT(refined_near, 0.5 * g_near);  // measured: 0.28 of G's error
    }
    EXPECT_GT(refined_whole, g_whole);
  }
}

// A worker's scratch (TrainingScratch) carries nothing from one face to the
// next: whether its sets had other sizes (other options) or the same ones.
TEST(TrainedFace, AScratchUsedBeforeGivesTheSameModelAsNone) {
  const Face& f = rendered_face();
  State turned = f.b0;
  turned[kRy] += 8.0f;
  cv::Mat colour, grey;
  f.scene->render(turned, colour);
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  const TrackerOptions options;
  const TrainedFace fresh = train_face(f.scene->geometry(), f.scene->camera(), turned, grey, options, *f.layouts);
  TrainingScratch scratch;
  TrackerOptions fewer_rows = options;
  fewer_rows.photometric.augment_states = 50;
  train_face(f.scene->geometry(), f.scene->camera(), f.b0, f.grey, fewer_rows, *f.layouts, &scratch);
  for (const char* before : {"other sizes", "the same sizes"}) {
    SCOPED_TRACE(before);
    const TrainedFace reused =
        train_face(f.scene->geometry(), f.scene->camera(), turned, grey, options, *f.layouts, &scratch);
    ASSERT_EQ(reused.stages.size(), fresh.stages.size());
    for (std::size_t k = 0; k < fresh.stages.size(); ++k) {
      EXPECT_EQ(reused.stages[k].params, fresh.stages[k].params);
      EXPECT_TRUE(reused.stages[k].regression.G == fresh.stages[k].regression.G) << "stage " << k;
      EXPECT_TRUE(reused.stages[k].refinement.G == fresh.stages[k].refinement.G) << "stage " << k;
    }
    EXPECT_EQ(reused.reference, fresh.reference);
  }
}

// Trained at a turned head, the pixels whose surface faced the camera less
// squarely than min_training_facing get no weight: their rows of G (and of
// the refinement's G) are zero, every other row is not, and they lie on the
// half of the face turned away. With 0 every pixel has weight.
TEST(TrainedFace, PixelsSeenObliquelyGetNoWeight) {
  const Face& f = rendered_face();
  const TrackerOptions options;
  ASSERT_GT(options.min_training_facing, 0.0f);
  TrackerOptions every = options;
  every.min_training_facing = 0.0f;
  auto zero_rows = [](const Eigen::MatrixXf& g, int i) { return g.row(i).cwiseAbs().maxCoeff() == 0.0f; };
  std::array<int, 2> far_side{};  // per turn: which half of SFI_1 holds most oblique pixels
  for (int turn : {0, 1}) {
    SCOPED_TRACE(turn == 0 ? "turned +23°" : "turned −23°");
    State turned = f.b0;
    turned[kRy] += turn == 0 ? 23.0f : -23.0f;
    cv::Mat colour, grey;
    f.scene->render(turned, colour);
    cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
    const TrainedFace masked = train_face(f.scene->geometry(), f.scene->camera(), turned, grey, options, *f.layouts);
    const TrainedFace all = train_face(f.scene->geometry(), f.scene->camera(), turned, grey, every, *f.layouts);
    for (std::size_t k = 0; k < masked.stages.size(); ++k) {
      const LinearStage& stage = masked.stages[k];
      const SfiLayout& layout = (*f.layouts)[stage.sfi];
      const std::vector<float> facing = pixel_facing(f.scene->geometry(), turned, layout);
      int oblique = 0, wrong = 0, unweighted_all = 0;
      std::array<int, 2> halves{};
      for (int i = 0; i < layout.pixel_count(); ++i) {
        const bool left_out = facing[static_cast<std::size_t>(i)] < options.min_training_facing;
        oblique += left_out;
        wrong += left_out != zero_rows(stage.regression.G, i) || left_out != zero_rows(stage.refinement.G, i);
        unweighted_all += zero_rows(all.stages[k].regression.G, i);
        if (left_out) ++halves[layout.col[static_cast<std::size_t>(i)] < 0.5f * static_cast<float>(layout.width) ? 0 : 1];
      }
      EXPECT_EQ(wrong, 0) << layout.name << ": rows of G whose weight does not follow the facing";
      EXPECT_EQ(unweighted_all, 0) << layout.name;
      if (stage.sfi == SfiKind::kPose) {
        EXPECT_GT(oblique, layout.pixel_count() / 20) << layout.name;
        const int side = halves[0] > halves[1] ? 0 : 1;
        EXPECT_GT(halves[side], 9 * halves[1 - side]) << layout.name;
        far_side[turn] = side;
      }
    }
  }
  EXPECT_NE(far_side[0], far_side[1]) << "turned the other way, the other half is seen obliquely";
}

}  // namespace
}  // namespace face
