#include "gazecast/predict/predictor_factory.hpp"

#include <filesystem>
#include <stdexcept>

#include "gazecast/model/learned_predictor.hpp"
#include "gazecast/predict/constant_velocity.hpp"

namespace gazecast {

std::unique_ptr<Predictor> MakePredictor(const std::string& spec) {
  if (spec == "constant-velocity") return std::make_unique<ConstantVelocityPredictor>();
  if (!std::filesystem::is_regular_file(spec))
    throw std::invalid_argument("model must be \"constant-velocity\" or a model file; no file " + spec);
  return model::LoadLearnedPredictor(spec);
}

}  // namespace gazecast
