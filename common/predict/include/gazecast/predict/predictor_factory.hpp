// Predictors by name: "default" (the shipped model, models/gazecast-default.safetensors, or the file named
// by $GAZECAST_MODEL) or the path of a model file, served (served_predictor.hpp); "learned:default" or
// "learned:FILE", the model's own forecast alone; "constant-velocity".
#pragma once

#include <memory>
#include <string>

#include "gazecast/predict/predictor.hpp"

namespace gazecast {

// Throws std::invalid_argument (unknown name) or std::runtime_error (a model file that cannot be read).
std::unique_ptr<Predictor> MakePredictor(const std::string& spec);

std::string DefaultModelFile();

}  // namespace gazecast
