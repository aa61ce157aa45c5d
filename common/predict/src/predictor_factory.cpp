#include "gazecast/predict/predictor_factory.hpp"

#include <filesystem>
#include <stdexcept>

#include "gazecast/core/data_paths.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/predict/constant_velocity.hpp"
#include "gazecast/predict/frame_rate.hpp"
#include "gazecast/predict/served_predictor.hpp"

namespace gazecast {

std::string DefaultModelFile() {
  return DefaultModelPath();
}

std::unique_ptr<Predictor> MakePredictor(const std::string& spec) {
  if (spec == "constant-velocity") return std::make_unique<ConstantVelocityPredictor>();
  const bool learned_only = spec.rfind("learned:", 0) == 0;
  std::string file = learned_only ? spec.substr(8) : spec;
  if (file == "default") file = DefaultModelFile();
  if (!std::filesystem::is_regular_file(file))
    throw std::invalid_argument(
        "model must be \"default\", \"constant-velocity\", a model file or learned:FILE; no file " + file);
  std::shared_ptr<const model::ForecastModel> m = model::LoadModelForInference(file);
  std::unique_ptr<Predictor> at_its_rate;
  if (learned_only)
    at_its_rate = std::make_unique<LearnedPredictor>(m);
  else
    at_its_rate = std::make_unique<ServedPredictor>(m);
  return std::make_unique<NativeRatePredictor>(std::move(at_its_rate), m->frame_rate);
}

}  // namespace gazecast
