// The model file: safetensors (8-byte little-endian header length, a JSON header naming every tensor's
// dtype, shape and byte range, then the raw little-endian F32 tensors). "__metadata__" holds strings:
// format, architecture (JSON, with the onset settings), normalisation (JSON), serving (JSON), variant, data
// (JSON), metrics (JSON), model id.
// Tensors are named "vq.<param>", "gen.<param>" and (if the model has one) "goal.<param>" after the arenas'
// parameter names.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "gazecast/model/forecast_model.hpp"

namespace gazecast::model {

// 2: inputs in the canonical frame with tracked and gaze-valid flags, the onset settings and the serving
// blend.
constexpr const char* kModelFormat = "gazecast-model-3";

class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void SaveModel(const ForecastModel& model, const std::string& path);
// Throws ModelFileError naming the file and what is wrong: truncated, bad header, missing tensor, shape.
std::unique_ptr<ForecastModel> LoadModel(const std::string& path);
// LoadModel, then frozen for inference: what a predictor runs (ForecastModel::FreezeForInference).
std::unique_ptr<ForecastModel> LoadModelForInference(const std::string& path);
// The same from a file's bytes; `origin` names it in errors.
std::unique_ptr<ForecastModel> ParseModel(const std::string& bytes, const std::string& origin);
std::map<std::string, std::string> ReadModelMetadata(const std::string& path);

}  // namespace gazecast::model
