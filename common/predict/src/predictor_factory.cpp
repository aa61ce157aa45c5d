#include "gazecast/predict/predictor_factory.hpp"

#include <filesystem>
#include <stdexcept>

#include "gazecast/core/data_paths.hpp"
#include "gazecast/predict/constant_velocity.hpp"
#include "gazecast/predict/learned_predictor.hpp"

namespace gazecast {

std::string DefaultModelFile() {
  return DefaultModelPath();
}

std::unique_ptr<Predictor> MakePredictor(const std::string& spec) {
  if (spec == "constant-velocity") return std::make_unique<ConstantVelocityPredictor>();
  if (spec == "default") return LoadLearnedPredictor(DefaultModelFile());
  if (!std::filesystem::is_regular_file(spec))
    throw std::invalid_argument("model must be \"default\", \"constant-velocity\" or a model file; no file " +
                                spec);
  return LoadLearnedPredictor(spec);
}

}  // namespace gazecast
