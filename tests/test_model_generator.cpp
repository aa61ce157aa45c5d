// The whole transformer against central differences for every fusion variant (parameters, gaze and object
// inputs), cached against uncached decoding, and invariance to the order objects arrive in.
#include <gtest/gtest.h>

#include <memory>

#include "gazecast/model/generator.hpp"
#include "model_grad_check.hpp"

namespace gazecast::model {
namespace {

using testing::CheckInput;
using testing::CheckParams;
using testing::MatD;
using testing::RandomMat;

GeneratorConfig TinyConfig(Fusion fusion) {
  GeneratorConfig c;
  c.dim = 8, c.heads = 2, c.layers = 2, c.max_tokens = 8, c.fusion = fusion, c.last_code_weight = 3.0;
  return c;
}

GeneratorInput<double> RandomInput(Rng& rng, int tokens, int objects) {
  GeneratorInput<double> in;
  for (int t = 0; t < tokens; ++t) in.codes.push_back(rng.Int(0, 5));
  in.gaze = RandomMat(tokens, kGazeFeatureDims, rng);
  in.objects = RandomMat(objects, kObjectFeatureDims, rng);
  return in;
}

// A generator of the served size (float, 3 layers of 128, 64 codes), frozen for inference as served; its
// products are large enough for Eigen to choose other paths for one row than for many.
constexpr int kServedLayers = 3;
std::unique_ptr<Generator<float>> FrozenServedSizeGenerator(uint64_t seed, Rng& rng) {
  GeneratorConfig c;
  c.dim = 128, c.heads = 4, c.layers = kServedLayers, c.max_tokens = 32, c.fusion = Fusion::kLinear;
  auto gen = std::make_unique<Generator<float>>(c, 64, seed);
  gen->arena().FillNormal(0, gen->arena().size(), 0.2, rng);
  gen->arena().FreezeForInference();
  return gen;
}

class ModelGenerator : public ::testing::TestWithParam<Fusion> {};

TEST_P(ModelGenerator, GradientCheck) {
  Generator<double> gen(TinyConfig(GetParam()), 6, 11);
  Rng rng(12);
  gen.arena().FillNormal(0, gen.arena().size(), 0.3, rng);  // larger than the init, to exercise every path
  GeneratorInput<double> in = RandomInput(rng, 5, 3);
  const MatD upstream = RandomMat(6, 7, rng);
  auto loss = [&] { return gen.Forward(in).cwiseProduct(upstream).sum(); };
  gen.Forward(in);
  gen.arena().ZeroGrad();
  const GeneratorGradients<double> g = gen.Backward(upstream);
  CheckParams(&gen.arena(), loss, rng, 10);
  CheckInput(&in.objects, g.objects, loss, "objects");
  if (GetParam() != Fusion::kNone) CheckInput(&in.gaze, g.gaze, loss, "gaze");
}

TEST_P(ModelGenerator, CachedDecodingGivesTheSameLogits) {
  Generator<double> gen(TinyConfig(GetParam()), 6, 13);
  Rng rng(14);
  const GeneratorInput<double> in = RandomInput(rng, 6, 4);
  const MatD full = gen.Forward(in);
  MatD logits;
  DecodeState<double> state = gen.Begin(in.objects, &logits);
  EXPECT_LT((logits - full.row(0)).cwiseAbs().maxCoeff(), 1e-12);
  for (int t = 0; t < 6; ++t) {
    logits = gen.Step(in.codes[t], in.gaze.row(t), &state);
    EXPECT_LT((logits - full.row(t + 1)).cwiseAbs().maxCoeff(), 1e-12) << "position " << t + 1;
  }
  // A prefix in one pass (prefill), then one more step, gives the same as step by step.
  DecodeState<double> prefilled = gen.Begin(in.objects, &logits);
  const std::vector<int> prefix(in.codes.begin(), in.codes.begin() + 4);
  logits = gen.Extend(prefix, in.gaze.topRows(4), &prefilled);
  EXPECT_LT((logits - full.row(4)).cwiseAbs().maxCoeff(), 1e-12);
  logits = gen.Step(in.codes[4], in.gaze.row(4), &prefilled);
  EXPECT_LT((logits - full.row(5)).cwiseAbs().maxCoeff(), 1e-12);
  // The object token and that prefix in one pass, then one more step.
  DecodeState<double> begun = gen.Begin(in.objects, prefix, in.gaze.topRows(4), &logits);
  EXPECT_LT((logits - full.row(4)).cwiseAbs().maxCoeff(), 1e-12);
  logits = gen.Step(in.codes[4], in.gaze.row(4), &begun);
  EXPECT_LT((logits - full.row(5)).cwiseAbs().maxCoeff(), 1e-12);
}

// A server continues a device's kept transformer state with the newly observed codes instead of reading the
// whole prefix again; that must be exactly what reading it again computes, at a served model's size (float,
// frozen for inference as served; products large enough for Eigen to choose other paths for one row than
// for many).
TEST(ModelGeneratorCache, ExtendingAKeptStateEqualsExtendingAtOnceToTheBit) {
  Rng rng(22);
  const std::unique_ptr<Generator<float>> frozen = FrozenServedSizeGenerator(21, rng);
  const Generator<float>& gen = *frozen;
  const GeneratorInput<double> in = RandomInput(rng, 12, 3);
  const Mat<float> objects = in.objects.cast<float>(), gaze = in.gaze.cast<float>();
  for (int kept : {1, 5, 11}) {
    Mat<float> logits;
    DecodeState<float> at_once = gen.Begin(objects, &logits);
    const Mat<float> all = gen.Extend(in.codes, gaze, &at_once);
    DecodeState<float> continued = gen.Begin(objects, &logits);
    gen.Extend({in.codes.begin(), in.codes.begin() + kept}, gaze.topRows(kept), &continued);
    const Mat<float> rest =
        gen.Extend({in.codes.begin() + kept, in.codes.end()}, gaze.bottomRows(12 - kept), &continued);
    EXPECT_TRUE(rest == all) << kept << " tokens kept: " << (rest - all).cwiseAbs().maxCoeff();
    for (int l = 0; l < kServedLayers; ++l)
      EXPECT_TRUE(continued.caches[l].k == at_once.caches[l].k &&
                  continued.caches[l].v == at_once.caches[l].v)
          << "layer " << l;
  }
}

// A fresh forecast reads the object token and its observed codes in one pass (one stream of the weights
// instead of two); that must be what the object token's pass and then the codes' compute.
TEST(ModelGeneratorCache, BeginningWithThePrefixEqualsBeginThenExtendToTheBit) {
  Rng rng(26);
  const std::unique_ptr<Generator<float>> frozen = FrozenServedSizeGenerator(25, rng);
  const Generator<float>& gen = *frozen;
  for (int observed : {1, 2, 11}) {
    const GeneratorInput<double> in = RandomInput(rng, observed, 3);
    const Mat<float> objects = in.objects.cast<float>(), gaze = in.gaze.cast<float>();
    Mat<float> logits;
    DecodeState<float> apart = gen.Begin(objects, &logits);
    const Mat<float> apart_logits = gen.Extend(in.codes, gaze, &apart);
    Mat<float> together_logits;
    const DecodeState<float> together = gen.Begin(objects, in.codes, gaze, &together_logits);
    EXPECT_TRUE(together_logits == apart_logits) << observed << " codes";
    EXPECT_EQ(together.position, apart.position);
    for (int l = 0; l < kServedLayers; ++l)
      EXPECT_TRUE(together.caches[l].length == apart.caches[l].length &&
                  together.caches[l].k == apart.caches[l].k && together.caches[l].v == apart.caches[l].v)
          << observed << " codes, layer " << l;
  }
}

// A decoding begun into a state another decoding has used (its caches filled, its position on) is a fresh
// Begin's, to the bit, and so are its steps.
TEST(ModelGeneratorCache, BeginningIntoAUsedStateEqualsAFreshBeginToTheBit) {
  Rng rng(28);
  const std::unique_ptr<Generator<float>> frozen = FrozenServedSizeGenerator(27, rng);
  const Generator<float>& gen = *frozen;
  Mat<float> used_logits;
  const GeneratorInput<double> before = RandomInput(rng, 11, 4);
  DecodeState<float> used =
      gen.Begin(before.objects.cast<float>(), before.codes, before.gaze.cast<float>(), &used_logits);
  gen.Step(5, before.gaze.topRows(1).cast<float>(), &used);
  for (int observed : {2, 1, 7}) {
    const GeneratorInput<double> in = RandomInput(rng, observed, 2);
    const Mat<float> objects = in.objects.cast<float>(), gaze = in.gaze.cast<float>();
    Mat<float> fresh_logits, into_logits;
    DecodeState<float> fresh = gen.Begin(objects, in.codes, gaze, &fresh_logits);
    gen.BeginInto(objects, in.codes, gaze, &used, &into_logits);
    EXPECT_TRUE(into_logits == fresh_logits) << observed << " codes";
    for (int code : {3, 9}) {
      const Mat<float> fresh_step = gen.Step(code, gaze.bottomRows(1), &fresh);
      EXPECT_TRUE(gen.Step(code, gaze.bottomRows(1), &used) == fresh_step) << observed << " codes, step";
    }
    EXPECT_EQ(used.position, fresh.position);
  }
}

// Several devices' decoding steps in one pass over the weights must each be what the device's own Step
// computes, as devices come and go between steps (a decoding ends when it predicts End).
TEST(ModelGeneratorCache, StepsOfSeveralDecodingsAtOnceEqualEachAloneToTheBit) {
  Rng rng(24);
  const std::unique_ptr<Generator<float>> frozen = FrozenServedSizeGenerator(23, rng);
  const Generator<float>& gen = *frozen;
  const int devices = 5;
  std::vector<DecodeState<float>> together, alone;
  for (int d = 0; d < devices; ++d) {
    const GeneratorInput<double> in = RandomInput(rng, d + 1, d + 1);
    Mat<float> logits;
    together.push_back(gen.Begin(in.objects.cast<float>(), &logits));
    gen.Extend(in.codes, in.gaze.cast<float>(), &together.back());
  }
  alone = together;
  for (int round = 0; round < 4; ++round) {
    std::vector<int> codes, which;
    std::vector<DecodeState<float>*> states;
    for (int d = round % 2; d < devices - round / 2; ++d) {
      which.push_back(d);
      codes.push_back(rng.Int(0, 63));
      states.push_back(&together[static_cast<size_t>(d)]);
    }
    const Mat<float> gaze = RandomMat(static_cast<int>(codes.size()), kGazeFeatureDims, rng).cast<float>();
    const Mat<float> batched = gen.StepEach(codes, gaze, states);
    ASSERT_EQ(batched.rows(), static_cast<int>(codes.size()));
    for (size_t i = 0; i < which.size(); ++i) {
      DecodeState<float>& own = alone[static_cast<size_t>(which[i])];
      const Mat<float> single = gen.Step(codes[i], gaze.row(static_cast<int>(i)), &own);
      EXPECT_TRUE(batched.row(static_cast<int>(i)) == single)
          << "round " << round << ", device " << which[i] << ": "
          << (batched.row(static_cast<int>(i)) - single).cwiseAbs().maxCoeff();
      EXPECT_EQ(states[i]->position, own.position);
      for (int l = 0; l < kServedLayers; ++l)
        EXPECT_TRUE(states[i]->caches[l].k == own.caches[l].k && states[i]->caches[l].v == own.caches[l].v)
            << "round " << round << ", device " << which[i] << ", layer " << l;
    }
  }
  EXPECT_THROW(gen.StepEach({1, 2}, Mat<float>::Zero(1, kGazeFeatureDims), {&together[0], &together[1]}),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Fusions, ModelGenerator,
                         ::testing::Values(Fusion::kLinear, Fusion::kConv, Fusion::kSum, Fusion::kNone),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(ModelGeneratorObjects, OrderDoesNotChangeTheForecast) {
  Generator<float> gen(TinyConfig(Fusion::kLinear), 6, 15);
  Rng rng(16);
  GeneratorInput<float> in;
  in.codes = {1, 4, 2};
  in.gaze = RandomMat(3, kGazeFeatureDims, rng).cast<float>();
  in.objects = RandomMat(5, kObjectFeatureDims, rng).cast<float>();
  const Mat<float> reference = gen.Forward(in);
  GeneratorInput<float> shuffled = in;
  const int order[5] = {3, 0, 4, 1, 2};
  for (int o = 0; o < 5; ++o) shuffled.objects.row(o) = in.objects.row(order[o]);
  EXPECT_EQ(gen.Forward(shuffled), reference);  // bit for bit: max pooling does not depend on order
}

TEST(ModelGeneratorObjects, NoObjectsStillDecodes) {
  Generator<float> gen(TinyConfig(Fusion::kSum), 6, 17);
  Mat<float> logits;
  gen.Begin(Mat<float>(0, kObjectFeatureDims), &logits);
  EXPECT_EQ(logits.cols(), 7);
  EXPECT_TRUE(logits.allFinite());
}

}  // namespace
}  // namespace gazecast::model
