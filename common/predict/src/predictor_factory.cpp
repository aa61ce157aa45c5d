#include "gazecast/predict/predictor_factory.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "gazecast/predict/constant_velocity.hpp"
#include "gazecast/predict/learned_predictor.hpp"

namespace gazecast {

std::string DefaultModelFile() {
  const char* file = std::getenv("GAZECAST_MODEL");
  return file && *file ? file : GAZECAST_DEFAULT_MODEL_FILE;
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
