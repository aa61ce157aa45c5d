// Every layer's hand-written backward against central differences, parameters and inputs, with a random
// upstream gradient (loss = Σ upstream ⊙ output).
#include <gtest/gtest.h>

#include "gazecast/model/attention.hpp"
#include "gazecast/model/conv1d.hpp"
#include "gazecast/model/embedding.hpp"
#include "gazecast/model/kernels.hpp"
#include "gazecast/model/layer_norm.hpp"
#include "gazecast/model/layers.hpp"
#include "gazecast/model/linear.hpp"
#include "gazecast/model/loss.hpp"
#include "gazecast/model/object_encoder.hpp"
#include "gazecast/model/resblock.hpp"
#include "model_grad_check.hpp"

namespace gazecast::model {
namespace {

using testing::CheckInput;
using testing::CheckParams;
using testing::MatD;
using testing::RandomMat;

// Runs forward + backward of a layer with parameters on a random input and checks both gradients.
template <class Layer>
void CheckLayer(Layer* layer, ParamArena<double>* arena, MatD x, int out_rows, int out_cols, Rng& rng) {
  const MatD upstream = RandomMat(out_rows, out_cols, rng);
  auto loss = [&] { return layer->Forward(x).cwiseProduct(upstream).sum(); };
  const MatD y = layer->Forward(x);
  ASSERT_EQ(y.rows(), out_rows);
  ASSERT_EQ(y.cols(), out_cols);
  arena->ZeroGrad();
  const MatD dx = layer->Backward(upstream);
  CheckParams(arena, loss, rng);
  CheckInput(&x, dx, loss, "input");
  EXPECT_TRUE(layer->Apply(x).isApprox(layer->Forward(x), 1e-12));
}

TEST(ModelLayers, Linear) {
  Rng rng(1);
  ParamArena<double> arena;
  Linear<double> layer(&arena, "fc", 5, 3, rng);
  arena.FillNormal(0, arena.size(), 0.5, rng);
  CheckLayer(&layer, &arena, RandomMat(4, 5, rng), 4, 3, rng);
}

struct ConvCase {
  ConvShape shape;
  int t_in, t_out;
};

TEST(ModelLayers, Conv1dKernelStrideDilationPadding) {
  const ConvCase cases[] = {
      {{3, 4, 3, 1, 1, 1}, 8, 8},     // the trunk's k3 same-length convolution
      {{4, 3, 4, 2, 1, 1}, 8, 4},     // the k4 stride-2 downsampling
      {{3, 3, 3, 1, 3, 3}, 9, 9},     // dilation 3
      {{2, 5, 1, 1, 1, 0}, 6, 6},     // pointwise
      {{2, 2, 3, 2, 2, 0}, 11, 4},    // stride and dilation together, no padding
      {{3, 4, 3, 1, 1, 2, 0}, 8, 8},  // causal k3: two zeros on the left only
      {{4, 3, 4, 2, 1, 2, 0}, 8, 4},  // the causal encoder's stride-2 downsampling
      {{3, 3, 3, 1, 3, 6, 0}, 9, 9},  // causal dilation 3
  };
  for (const auto& c : cases) {
    Rng rng(2);
    ParamArena<double> arena;
    Conv1d<double> conv(&arena, "conv", c.shape, rng);
    arena.FillNormal(0, arena.size(), 0.5, rng);
    EXPECT_EQ(c.shape.OutLength(c.t_in), c.t_out);
    CheckLayer(&conv, &arena, RandomMat(c.t_in, c.shape.in, rng), c.t_out, c.shape.out, rng);
  }
}

TEST(ModelLayers, Conv1dMatchesDirectSum) {
  Rng rng(3);
  ParamArena<double> arena;
  const ConvShape s{2, 3, 3, 2, 2, 2};
  Conv1d<double> conv(&arena, "conv", s, rng);
  arena.FillNormal(0, arena.size(), 1.0, rng);
  const MatD x = RandomMat(7, 2, rng);
  const MatD y = conv.Forward(x);
  const auto w = arena.ValueMat(0, s.out, s.kernel * s.in);
  const auto b = arena.ValueRow(arena.Find("conv.bias")->offset, s.out);
  for (int t = 0; t < y.rows(); ++t)
    for (int o = 0; o < s.out; ++o) {
      double sum = b(o);
      for (int k = 0; k < s.kernel; ++k) {
        const int src = t * s.stride - s.pad + k * s.dilation;
        if (src < 0 || src >= x.rows()) continue;
        for (int i = 0; i < s.in; ++i) sum += w(o, k * s.in + i) * x(src, i);
      }
      EXPECT_NEAR(y(t, o), sum, 1e-12);
    }
}

TEST(ModelLayers, LayerNorm) {
  Rng rng(4);
  ParamArena<double> arena;
  LayerNorm<double> norm(&arena, "ln", 6);
  arena.FillNormal(0, arena.size(), 1.0, rng);
  CheckLayer(&norm, &arena, RandomMat(3, 6, rng, 2.0), 3, 6, rng);
}

TEST(ModelLayers, ResidualDilatedBlock) {
  Rng rng(5);
  ParamArena<double> arena;
  ResBlock<double> block(&arena, "res", 4, 3, rng);
  CheckLayer(&block, &arena, RandomMat(8, 4, rng), 8, 4, rng);
}

template <class Layer>
void CheckStateless(Layer* layer, MatD x, int out_rows, Rng& rng) {
  const MatD upstream = RandomMat(out_rows, static_cast<int>(x.cols()), rng);
  auto loss = [&] { return layer->Forward(x).cwiseProduct(upstream).sum(); };
  layer->Forward(x);
  const MatD dx = layer->Backward(upstream);
  CheckInput(&x, dx, loss, "input");
}

TEST(ModelLayers, ReluGeluUpsample) {
  Rng rng(6);
  Relu<double> relu;
  CheckStateless(&relu, RandomMat(4, 5, rng), 4, rng);
  Gelu<double> gelu;
  CheckStateless(&gelu, RandomMat(4, 5, rng, 2.0), 4, rng);
  Upsample2<double> up;
  CheckStateless(&up, RandomMat(3, 4, rng), 6, rng);
  const MatD x = RandomMat(2, 3, rng);
  const MatD y = up.Forward(x);
  EXPECT_EQ(y.row(2), x.row(1));
  EXPECT_EQ(y.row(3), x.row(1));
}

TEST(ModelLayers, Embedding) {
  Rng rng(7);
  ParamArena<double> arena;
  Embedding<double> table(&arena, "emb", 5, 3, rng, 1.0);
  const std::vector<int> ids = {4, 1, 4, 0};
  const MatD upstream = RandomMat(4, 3, rng);
  auto loss = [&] { return table.Forward(ids).cwiseProduct(upstream).sum(); };
  table.Forward(ids);
  arena.ZeroGrad();
  table.Backward(upstream);
  CheckParams(&arena, loss, rng);
}

TEST(ModelLayers, CausalSelfAttention) {
  Rng rng(8);
  ParamArena<double> arena;
  CausalSelfAttention<double> attn(&arena, "attn", 8, 2, rng, 0.3);
  MatD x = RandomMat(5, 8, rng);
  const MatD upstream = RandomMat(5, 8, rng);
  auto loss = [&] { return attn.Forward(x).cwiseProduct(upstream).sum(); };
  attn.Forward(x);
  arena.ZeroGrad();
  const MatD dx = attn.Backward(upstream);
  CheckParams(&arena, loss, rng);
  CheckInput(&x, dx, loss, "input");
}

TEST(ModelLayers, AttentionIsCausalAndStepMatchesForward) {
  Rng rng(9);
  ParamArena<double> arena;
  CausalSelfAttention<double> attn(&arena, "attn", 8, 4, rng, 0.3);
  MatD x = RandomMat(6, 8, rng);
  const MatD full = attn.Forward(x);
  KvCache<double> cache;
  cache.Reset(6, 8);
  for (int t = 0; t < 6; ++t) EXPECT_TRUE(attn.Step(x.row(t), &cache).isApprox(full.row(t), 1e-12)) << t;
  x.row(5).setRandom();  // the future does not change the past
  EXPECT_TRUE(attn.Forward(x).topRows(5).isApprox(full.topRows(5), 1e-12));
}

TEST(ModelLayers, ObjectEncoderMaxPool) {
  Rng rng(10);
  ParamArena<double> arena;
  ObjectEncoder<double> enc(&arena, "obj", 12, 6, rng);
  CheckLayer(&enc, &arena, RandomMat(3, 12, rng), 1, 6, rng);
}

TEST(ModelLayers, WeightedCrossEntropy) {
  Rng rng(11);
  MatD logits = RandomMat(4, 6, rng, 2.0);
  const std::vector<int> targets = {0, 5, 2, 2};
  const std::vector<double> weights = {1, 1, 1, 3};
  MatD dlogits;
  WeightedCrossEntropy(logits, targets, weights, &dlogits);
  CheckInput(
      &logits, dlogits, [&] { return WeightedCrossEntropy<double>(logits, targets, weights, nullptr); },
      "logits");
  // Uniform logits give log(classes), whatever the weights.
  EXPECT_NEAR(WeightedCrossEntropy<double>(MatD::Zero(4, 6), targets, weights, nullptr), std::log(6.0),
              1e-12);
}

TEST(ModelLayers, SmoothL1BothBranches) {
  Rng rng(12);
  MatD pred = RandomMat(5, 4, rng);
  const MatD target = RandomMat(5, 4, rng);
  MatD dpred;
  SmoothL1(pred, target, 0.5, &dpred);
  CheckInput(
      &pred, dpred, [&] { return SmoothL1<double>(pred, target, 0.5, nullptr); }, "pred");
  MatD a(1, 2), b = MatD::Zero(1, 2);
  a << 0.1, -2.0;
  EXPECT_NEAR(SmoothL1<double>(a, b, 0.5, nullptr), (0.5 * 0.01 / 0.5 + (2.0 - 0.25)) / 2, 1e-12);
}

}  // namespace
}  // namespace gazecast::model

namespace gazecast::model {
namespace {

// Every Affine variant the CPU can run, from weights as stored and from weights transposed, gives what a
// double-precision product gives, for the shapes the model uses and ragged ones.
TEST(Kernels, EveryInstructionSetComputesTheSameAffineMap) {
  Rng rng(31);
  struct Variant {
    const char* name;
    bool runs;
    void (*affine)(const float*, int, int, const float*, int, const float*, float*);
    void (*affine_transposed)(const float*, int, int, const float*, int, int, const float*, float*);
  };
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma");
  const Variant variants[] = {{"baseline", true, kernels::AffineBaseline, kernels::AffineTransposedBaseline},
                              {"avx2+fma", avx2, kernels::AffineAvx2, kernels::AffineTransposedAvx2},
                              {"avx512f", avx512, kernels::AffineAvx512, kernels::AffineTransposedAvx512},
                              {"dispatched", true, kernels::Affine, kernels::AffineTransposed}};
  for (const auto& [rows, in, out] : {std::tuple{1, 128, 384},
                                      {13, 128, 512},
                                      {44, 384, 96},
                                      {11, 288, 126},
                                      {3, 7, 5},
                                      {6, 12, 257},
                                      {2, 16, 33},
                                      {2, 16, 64},  // an odd chunk width's tail ends on the padded row's end
                                      {3, 9, 64}}) {
    const Mat<float> x = RandomMat(rows, in, rng).cast<float>(), w = RandomMat(out, in, rng).cast<float>();
    const int stride =
        (out + kernels::kTransposedAlign - 1) / kernels::kTransposedAlign * kernels::kTransposedAlign;
    Mat<float> wt = Mat<float>::Zero(in, stride);
    wt.leftCols(out) = w.transpose();
    const Mat<float> b = RandomMat(1, out, rng).cast<float>();
    Mat<float> reference = (x.cast<double>() * w.cast<double>().transpose()).cast<float>();
    reference.rowwise() += b.row(0);
    const double tolerance = 1e-4 * std::sqrt(in);
    for (const Variant& v : variants) {
      if (!v.runs) continue;
      const std::string shape = std::string(v.name) + " " + std::to_string(rows) + "x" + std::to_string(in) +
                                "->" + std::to_string(out);
      Mat<float> y = Mat<float>::Constant(rows, out, 1e9f);
      v.affine(x.data(), rows, in, w.data(), out, b.data(), y.data());
      EXPECT_LT((y - reference).cwiseAbs().maxCoeff(), tolerance) << shape;
      v.affine(x.data(), rows, in, w.data(), out, nullptr, y.data());
      EXPECT_LT((y.rowwise() + b.row(0) - reference).cwiseAbs().maxCoeff(), tolerance) << shape;
      y.setConstant(1e9f);
      v.affine_transposed(x.data(), rows, in, wt.data(), stride, out, b.data(), y.data());
      EXPECT_LT((y - reference).cwiseAbs().maxCoeff(), tolerance) << "transposed " << shape;
      v.affine_transposed(x.data(), rows, in, wt.data(), stride, out, nullptr, y.data());
      EXPECT_LT((y.rowwise() + b.row(0) - reference).cwiseAbs().maxCoeff(), tolerance)
          << "transposed " << shape;
    }
  }
  EXPECT_NE(std::string(kernels::InstructionSet()), "");
}

// A frozen arena keeps every matrix transposed beside it, and refuses changes that would leave the copy
// stale; a layer gives the same output frozen as not.
TEST(Kernels, AFrozenArenaServesTransposedWeightsAndIsReadOnly) {
  Rng rng(5);
  ParamArena<float> arena;
  Linear<float> layer(&arena, "fc", 12, 40, rng);
  const Mat<float> x = RandomMat(5, 12, rng).cast<float>();
  const Mat<float> before = layer.Apply(x);
  const size_t w = arena.Find("fc.weight")->offset;
  EXPECT_EQ(arena.Transposed(w).values, nullptr);
  arena.FreezeForInference();
  const auto wt = arena.Transposed(w);
  ASSERT_NE(wt.values, nullptr);
  EXPECT_EQ(wt.stride, 64);  // 40 outputs padded to whole 32-float rows
  const ParamArena<float>& read_only = arena;
  EXPECT_EQ(wt.values[1 * 64 + 3], read_only.Value(w)[3 * 12 + 1]);  // wᵀ(1, 3) = w(3, 1)
  EXPECT_EQ(wt.values[1 * 64 + 45], 0.0f);
  EXPECT_EQ(arena.Transposed(arena.Find("fc.bias")->offset).values, nullptr);
  EXPECT_LT((layer.Apply(x) - before).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_THROW(arena.Value(w), std::logic_error);
  EXPECT_THROW(arena.values(), std::logic_error);
  EXPECT_THROW(arena.Fill(w, 1, 0.0f), std::logic_error);
}

// Inference reads rows through views (RowsRef): a block of whole rows is read where it lies and gives the
// copy's output to the bit; a block of some columns, whose rows do not follow one another, is refused.
TEST(Kernels, InferenceReadsWholeRowsInPlaceAndRefusesPartialOnes) {
  Rng rng(6);
  ParamArena<float> arena;
  Linear<float> layer(&arena, "fc", 12, 40, rng);
  arena.FreezeForInference();
  const Mat<float> x = RandomMat(6, 16, rng).cast<float>();
  const Mat<float> rows = x.leftCols(12).middleRows(1, 4);
  Mat<float> from_copy, in_place;
  layer.ApplyInto(rows, &from_copy);
  const Mat<float> whole = x.leftCols(12);
  layer.ApplyInto(whole.middleRows(1, 4), &in_place);
  EXPECT_EQ(in_place, from_copy);
  EXPECT_THROW(layer.ApplyInto(x.leftCols(12), &in_place), std::invalid_argument);
}

}  // namespace
}  // namespace gazecast::model
