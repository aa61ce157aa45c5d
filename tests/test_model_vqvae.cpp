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

void CheckWholeVqVae(bool ema) {
  VqVae<double> vq(TinyConfig(ema), 7, 3);
  Rng rng(4);
  MatD x = RandomMat(8, 7, rng);
  vq.Forward(x);
  vq.quantizer().FreezeStopGradients();
  auto loss = [&] { return vq.Forward(x).total; };
  const VqLoss<double> base = vq.Forward(x);
  EXPECT_EQ(base.codes.size(), 2u);  // 8 frames → 2 codes
  EXPECT_EQ(base.reconstruction.rows(), 8);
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

TEST(ModelVqVae, QuantizesToTheNearestCode) {
  VqVae<double> vq(TinyConfig(false), 7, 5);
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
  VqVae<double> vq(TinyConfig(true), 7, 7);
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
