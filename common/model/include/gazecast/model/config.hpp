// Architecture of the two networks and how trial frames become tokens; stored in the model file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace gazecast::model {

constexpr int kFramesPerCode = 4;          // the VQ-VAE's temporal downsampling
constexpr int kPoseFeatureDims = 126 + 2;  // a frame's canonical joints and the two hands' tracked flags
constexpr int kGazeFrameDims = 4;          // a frame's canonical gaze point and its validity flag
constexpr int kGazeFeatureDims = kGazeFrameDims * kFramesPerCode;
constexpr int kObjectFeatureDims = 12;  // up to 4 key points × xyz, the last one repeated to fill

enum class Fusion { kLinear, kConv, kSum, kNone };
const char* ToString(Fusion fusion);
Fusion ParseFusion(const std::string& text);  // throws std::invalid_argument naming the text

struct VqConfig {
  int width = 96;     // W: channels of the convolutional trunk
  int code_dim = 64;  // D_c
  int codes = 256;    // K
  int res_depth = 2;  // residual dilated blocks per level
  int dilation_growth = 3;
  double recon_beta = 0.2;   // smooth-L1 β, in normalised units
  double commitment = 0.02;  // γ
  bool ema = true;           // EMA codebook with dead-code reset instead of the embedding loss
  double ema_decay = 0.99;
  // Encoder convolutions padded on the left only: code i depends on frames up to 4i + 3 alone, so the
  // codes of a prefix are the first codes of the whole sequence, and training tokenises the observed
  // frames exactly as the predictor does at inference. Model files without the key are non-causal.
  bool causal_encoder = true;
};

struct GeneratorConfig {
  int dim = 128;  // D_x
  int heads = 4;
  int layers = 3;
  int max_tokens = 32;  // object token + codes (+ room for End) the position table covers
  Fusion fusion = Fusion::kLinear;
  double last_code_weight = 4.0;  // cross-entropy weight of the sequence's last code (the final pose)
};

nlohmann::json ToJson(const VqConfig& c);
nlohmann::json ToJson(const GeneratorConfig& c);
VqConfig VqConfigFromJson(const nlohmann::json& j);
GeneratorConfig GeneratorConfigFromJson(const nlohmann::json& j);

}  // namespace gazecast::model
