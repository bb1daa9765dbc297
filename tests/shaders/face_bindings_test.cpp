// The binding table of shaders/face_bindings.h against what every compiled
// face shader declares (its SPIR-V, reflected by spirv_bindings.cpp), and
// the reflection itself against hand-made disagreements.
#include "face_bindings.h"
#include "face_shaders.h"
#include "spirv_bindings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>

namespace face {
namespace {

using shaders::Kernel;
using testing::declared_bindings;
using testing::mismatches;

constexpr std::array kAllKernels = {Kernel::kSolve, Kernel::kStats,  Kernel::kReduce, Kernel::kUpdateReference,
                                    Kernel::kWarp,  Kernel::kStep,   Kernel::kCommit, Kernel::kFinish};
static_assert(kAllKernels.size() == shaders::kKernelCount);

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(FaceBindings, EveryShaderAgreesWithTheTable) {
  for (Kernel k : kAllKernels) {
    const auto declared = declared_bindings(shaders::spirv(k));
    EXPECT_FALSE(declared.empty()) << shaders::kernel_name(k) << " declares no binding: the reflection is broken";
    const auto problems = mismatches(declared, shaders::kFaceBindings, shaders::kernel_name(k));
    EXPECT_TRUE(problems.empty()) << joined(problems);
  }
}

TEST(FaceBindings, EveryTableEntryIsUsedBySomeShader) {
  std::set<std::uint32_t> used;
  for (Kernel k : kAllKernels) {
    for (const auto& d : declared_bindings(shaders::spirv(k))) used.insert(d.binding);
  }
  for (const auto& spec : shaders::kFaceBindings) {
    EXPECT_TRUE(used.count(spec.binding)) << "binding " << spec.binding << " ('" << spec.name
                                          << "') is in the table but in no shader";
  }
}

TEST(FaceBindings, PoolSizesCountTheTable) {
  EXPECT_EQ(shaders::binding_count(shaders::kUniformTexel) + shaders::binding_count(shaders::kStorageTexel) +
                shaders::binding_count(shaders::kStorageBuffer),
            std::uint32_t{FACE_BINDING_COUNT});
  EXPECT_EQ(shaders::binding_count(shaders::kStorageTexel), 1u);  // the model rows, written by update_reference
}

// A copy of the table with one entry changed by `edit`.
template <typename Edit>
std::array<shaders::BindingSpec, FACE_BINDING_COUNT> table_with(std::uint32_t binding, Edit edit) {
  auto table = shaders::kFaceBindings;
  edit(table[binding]);
  return table;
}

// Each kind of disagreement is found, and said in words naming the binding.
TEST(FaceBindings, ReflectionFindsEachKindOfDisagreement) {
  const auto commit = declared_bindings(shaders::spirv(Kernel::kCommit));
  ASSERT_TRUE(mismatches(commit, shaders::kFaceBindings, "commit.comp").empty());

  auto expect_one = [&](const auto& table, const std::string& words) {
    const auto problems = mismatches(commit, table, "commit.comp");
    ASSERT_EQ(problems.size(), 1u) << joined(problems);
    EXPECT_NE(problems[0].find(words), std::string::npos) << problems[0];
  };
  // commit.comp: slots (usamplerBuffer), model_rw (r32f imageBuffer), Batch and Candidate (buffers).
  expect_one(table_with(FACE_BINDING_CANDIDATE, [](auto& b) { b.type = shaders::kUniformTexel; }),
             "binding 18 ('Candidate') is a storage buffer in the shader but a uniform texel buffer in the table");
  expect_one(table_with(FACE_BINDING_SLOTS, [](auto& b) { b.format = VK_FORMAT_R32G32B32A32_SFLOAT; }),
             "binding 5 ('slots'): the shader reads other components");
  expect_one(table_with(FACE_BINDING_BATCH, [](auto& b) { b.name = "Entries"; }),
             "binding 16 ('Batch') is named 'Entries' in the table");

  auto renumbered = shaders::kFaceBindings;
  renumbered[FACE_BINDING_BATCH].binding = 40;  // the table says 40, the shader 16
  expect_one(renumbered, "binding 16 ('Batch') is not in the binding table");
}

TEST(FaceBindings, StorageTexelFormatMustMatchExactly) {
  // R32G32B32A32_SFLOAT has the same component type as r32f but another layout.
  const auto update = declared_bindings(shaders::spirv(Kernel::kUpdateReference));
  const auto table = table_with(FACE_BINDING_MODEL_RW, [](auto& b) { b.format = VK_FORMAT_R32G32B32A32_SFLOAT; });
  const auto problems = mismatches(update, table, "update_reference.comp");
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_NE(problems[0].find("SPIR-V image format 3"), std::string::npos) << problems[0];
}

TEST(FaceBindings, RejectsWordsThatAreNotSpirv) {
  const std::uint32_t garbage[] = {1, 2, 3, 4, 5, 6};
  EXPECT_THROW(declared_bindings(garbage), std::invalid_argument);
  const auto solve = shaders::spirv(Kernel::kSolve);
  std::vector<std::uint32_t> truncated(solve.begin(), solve.end());
  truncated.push_back(0xFFFF0000u);  // an instruction claiming 65535 words
  EXPECT_THROW(declared_bindings(truncated), std::invalid_argument);
}

}  // namespace
}  // namespace face
