// The whole VQ-VAE against central differences (stop-gradient operands frozen at the base point, so the
// straight-through gradient is the true gradient of the checked function), and its codebook behaviour.
#include <gtest/gtest.h>

#include "gazecast/model/vqvae.hpp"
#include "model_grad_check.hpp"

namespace gazecast::model {
namespace {

using testing::CheckInput;
using testing::CheckParams;
using testing::MatD;
using testing::RandomMat;

VqConfig TinyConfig(bool ema) {
  VqConfig c;
  c.width = 6, c.code_dim = 4, c.codes = 5, c.res_depth = 2, c.ema = ema, c.recon_beta = 0.5,
  c.commitment = 0.25;
  return c;
}

void CheckWholeVqVae(bool ema, bool causal = true) {
  VqConfig config = TinyConfig(ema);
  config.causal_encoder = causal;
  VqVae<double> vq(config, 7, 5, 3);
  Rng rng(4);
  // Small random biases: with the zero initial biases, a causal convolution whose real inputs are all
  // ReLU-zeroed outputs exactly 0, on a ReLU's kink, where central differences disagree with any gradient.
  for (const auto& p : vq.arena().params())
    if (p.name.size() > 5 && p.name.compare(p.name.size() - 5, 5, ".bias") == 0)
      vq.arena().FillNormal(p.offset, p.size, 0.1, rng);
  MatD x = RandomMat(8, 7, rng);
  const MatD target = RandomMat(8, 5, rng);  // the input's channels need not be what is reconstructed
  vq.Forward(x, target);
  vq.quantizer().FreezeStopGradients();
  auto loss = [&] { return vq.Forward(x, target).total; };
  const VqLoss<double> base = vq.Forward(x, target);
  EXPECT_EQ(base.codes.size(), 2u);  // 8 frames → 2 codes
  EXPECT_EQ(base.reconstruction.rows(), 8);
  EXPECT_EQ(base.reconstruction.cols(), 5);
  vq.arena().ZeroGrad();
  const MatD dx = vq.Backward(1.0);
  CheckParams(&vq.arena(), loss, rng, 12);
  CheckInput(&x, dx, loss, "poses");
}

TEST(ModelVqVae, GradientCheckEmbeddingLoss) {
  CheckWholeVqVae(false);
}
TEST(ModelVqVae, GradientCheckEma) {
  CheckWholeVqVae(true);
}

TEST(ModelVqVae, GradientCheckNonCausalEncoder) {
  CheckWholeVqVae(true, false);
}

// The causal encoder's code i depends on frames up to 4i + 3 only: a prefix's codes are the first codes
// of the whole sequence (training and inference tokenise alike), and changing frame 4i + 3 changes no
// code before i. The non-causal encoder does see the future.
TEST(ModelVqVae, CausalEncoderCodesDependOnPastFramesOnly) {
  Rng rng(11);
  const MatD x = RandomMat(32, 7, rng);
  VqConfig config = TinyConfig(true);
  config.width = 8, config.code_dim = 6;
  VqVae<double> vq(config, 7, 7, 12);
  const MatD full = vq.encoder().Apply(x);
  for (int n = 1; n <= 8; ++n) {
    const MatD prefix = vq.encoder().Apply(x.topRows(4 * n));
    ASSERT_EQ(prefix.rows(), n);
    EXPECT_LT((prefix - full.topRows(n)).cwiseAbs().maxCoeff(), 1e-12) << n << " codes";
  }
  MatD changed = x;
  changed.row(4 * 3 + 3).array() += 1.0;  // the last frame of code 3
  const MatD after = vq.encoder().Apply(changed);
  EXPECT_LT((after.topRows(3) - full.topRows(3)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((after.row(3) - full.row(3)).cwiseAbs().maxCoeff(), 1e-9);

  config.causal_encoder = false;
  VqVae<double> future(config, 7, 7, 12);
  const MatD seen = future.encoder().Apply(x).topRows(3);
  EXPECT_GT((future.encoder().Apply(changed).topRows(3) - seen).cwiseAbs().maxCoeff(), 1e-9);
}

// Encoding from the trace of an earlier input, as a device's memory does: a longer input, one changed in
// the middle, a shorter one and one sharing no row all give Apply's encoding to the bit once the arena is
// frozen, causal or not.
TEST(ModelVqVae, EncodingFromATraceIsApplyToTheBit) {
  for (const bool causal : {true, false}) {
    VqConfig config = TinyConfig(true);
    config.width = 24, config.code_dim = 8, config.causal_encoder = causal;
    VqVae<float> vq(config, 7, 7, 12);
    Rng rng(13);
    for (const auto& p : vq.arena().params()) vq.arena().FillNormal(p.offset, p.size, 0.3, rng);
    vq.arena().FreezeForInference();
    const Mat<float> x = RandomMat(48, 7, rng).cast<float>();
    EncoderTrace<float> trace;
    Mat<float> last;
    const auto expect_apply = [&](const Mat<float>& input, const std::string& what) {
      int unchanged = 0;
      while (unchanged < std::min(last.rows(), input.rows()) && last.row(unchanged) == input.row(unchanged))
        ++unchanged;
      const Mat<float> from_trace = vq.encoder().ApplyFrom(input, unchanged, &trace);
      const Mat<float> fresh = vq.encoder().Apply(input);
      ASSERT_EQ(from_trace.rows(), fresh.rows()) << what;
      EXPECT_TRUE(from_trace == fresh) << what << (causal ? ", causal" : ", not causal");
      std::vector<int> codes = {99};  // what was in the list before goes
      vq.EncodeFrom(input, static_cast<int>(input.rows()), &trace, &codes);
      EXPECT_EQ(codes, vq.Encode(input)) << what;
      last = input;
    };
    for (int frames = 8; frames <= 44; frames += 4) expect_apply(x.topRows(frames), std::to_string(frames));
    Mat<float> changed = x.topRows(44);
    changed.row(17).array() += 1.0f;
    expect_apply(changed, "row 17 changed");
    expect_apply(x.topRows(20), "shorter");
    expect_apply(x.bottomRows(24), "shifted");
  }
}

TEST(ModelVqVae, QuantizesToTheNearestCode) {
  VqVae<double> vq(TinyConfig(false), 7, 7, 5);
  Rng rng(6);
  const MatD e = RandomMat(10, 4, rng);
  const auto codes = vq.quantizer().Nearest(e);
  const MatD book = vq.quantizer().Lookup({0, 1, 2, 3, 4});
  for (int t = 0; t < 10; ++t)
    for (int k = 0; k < 5; ++k)
      EXPECT_LE((e.row(t) - book.row(codes[t])).squaredNorm(),
                (e.row(t) - book.row(k)).squaredNorm() + 1e-12);
}

TEST(ModelVqVae, EmaResetsDeadCodesToEncoderOutputs) {
  VqVae<double> vq(TinyConfig(true), 7, 7, 7);
  Rng rng(8);
  const MatD e = RandomMat(6, 4, rng);
  const std::vector<int> all_zero(6, 0);  // every row on code 0: codes 1..4 die after enough updates
  for (int i = 0; i < 1000; ++i) vq.quantizer().EmaUpdate(e, all_zero, rng);
  const MatD book = vq.quantizer().Lookup({1, 2, 3, 4});
  for (int k = 0; k < 4; ++k) {
    double nearest = 1e9;
    for (int t = 0; t < 6; ++t) nearest = std::min(nearest, (book.row(k) - e.row(t)).norm());
    EXPECT_LT(nearest, 1e-12) << "code " << k + 1 << " was not restarted at an encoder output";
  }
  EXPECT_LT((vq.quantizer().Lookup({0}).row(0) - e.colwise().mean()).norm(), 1e-3);
}

TEST(ModelVqVae, CodeUsage) {
  const CodeUsage u = MeasureCodeUsage({5, 5, 0, 5, 5});
  EXPECT_NEAR(u.perplexity, 4.0, 1e-12);
  EXPECT_EQ(u.dead, 1);
}

}  // namespace
}  // namespace gazecast::model
