#include "gazecast/model/config.hpp"

#include <stdexcept>

namespace gazecast::model {

const char* ToString(Fusion fusion) {
  switch (fusion) {
    case Fusion::kLinear:
      return "linear";
    case Fusion::kConv:
      return "conv";
    case Fusion::kSum:
      return "sum";
    case Fusion::kNone:
      return "none";
  }
  return "?";
}

Fusion ParseFusion(const std::string& text) {
  for (Fusion f : {Fusion::kLinear, Fusion::kConv, Fusion::kSum, Fusion::kNone})
    if (text == ToString(f)) return f;
  throw std::invalid_argument("unknown fusion variant '" + text + "' (linear, conv, sum or none)");
}

nlohmann::json ToJson(const VqConfig& c) {
  return {{"width", c.width},
          {"code_dim", c.code_dim},
          {"codes", c.codes},
          {"res_depth", c.res_depth},
          {"dilation_growth", c.dilation_growth},
          {"recon_beta", c.recon_beta},
          {"commitment", c.commitment},
          {"ema", c.ema},
          {"ema_decay", c.ema_decay},
          {"causal_encoder", c.causal_encoder},
          {"frames_per_code", kFramesPerCode}};
}

nlohmann::json ToJson(const GeneratorConfig& c) {
  return {{"dim", c.dim},
          {"heads", c.heads},
          {"layers", c.layers},
          {"max_tokens", c.max_tokens},
          {"fusion", ToString(c.fusion)},
          {"last_code_weight", c.last_code_weight}};
}

VqConfig VqConfigFromJson(const nlohmann::json& j) {
  VqConfig c;
  c.width = j.at("width");
  c.code_dim = j.at("code_dim");
  c.codes = j.at("codes");
  c.res_depth = j.at("res_depth");
  c.dilation_growth = j.at("dilation_growth");
  c.recon_beta = j.at("recon_beta");
  c.commitment = j.at("commitment");
  c.ema = j.at("ema");
  c.ema_decay = j.at("ema_decay");
  c.causal_encoder = j.value("causal_encoder", false);
  return c;
}

GeneratorConfig GeneratorConfigFromJson(const nlohmann::json& j) {
  GeneratorConfig c;
  c.dim = j.at("dim");
  c.heads = j.at("heads");
  c.layers = j.at("layers");
  c.max_tokens = j.at("max_tokens");
  c.fusion = ParseFusion(j.at("fusion").get<std::string>());
  c.last_code_weight = j.at("last_code_weight");
  return c;
}

}  // namespace gazecast::model
