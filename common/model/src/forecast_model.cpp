#include "gazecast/model/forecast_model.hpp"

#include <algorithm>

namespace gazecast::model {

std::unique_ptr<ForecastModel> ForecastModel::Create(const VqConfig& vq, const GeneratorConfig& generator,
                                                     uint64_t seed) {
  auto m = std::make_unique<ForecastModel>();
  m->vq_config = vq;
  m->generator_config = generator;
  m->vqvae = std::make_unique<VqVae<float>>(vq, kPoseFeatureDims, kPoseDims, seed);
  m->generator = std::make_unique<Generator<float>>(generator, vq.codes, seed + 1);
  return m;
}

void ForecastModel::FreezeForInference() {
  vqvae->arena().FreezeForInference();
  generator->arena().FreezeForInference();
  if (goal_net) goal_net->arena().FreezeForInference();
}

int ForecastModel::MaxInputCodes() const {
  const int horizon_codes = (max_horizon_frames + kFramesPerCode - 1) / kFramesPerCode;
  return std::max(1, generator_config.max_tokens - 1 - horizon_codes);
}

}  // namespace gazecast::model
