#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gazecast/cli_args.hpp"
#include "gazecast/model/evaluate.hpp"
#include "gazecast/model/model_file.hpp"
#include "model_data.hpp"

namespace gazecast::cli {

int RunInfo(int argc, char** argv) {
  const Args args(argc, argv, {"data", "frames"}, {"help", "eval"});
  if (args.Has("help") || args.Positional().size() != 1) {
    std::printf(
        "usage: gazecast info MODEL [--eval [--data DIR] [--frames 8,44]]\n"
        "Prints a model file's metadata (architecture, normalisation, variant, data, metrics). --eval\n"
        "measures it again on the held-out subjects its data description names.\n");
    return args.Has("help") ? 0 : 2;
  }
  const std::string path = args.Positional()[0];
  for (const auto& [key, value] : model::ReadModelMetadata(path)) {
    const auto parsed = nlohmann::json::parse(value, nullptr, false);
    if (key == "normalisation") {
      std::printf("%s: (per-dimension mean and std of %zu pose dimensions and the world points)\n",
                  key.c_str(), parsed.is_discarded() ? 0 : parsed["pose_mean"].size());
    } else if (!parsed.is_discarded() && parsed.is_structured()) {
      std::printf("%s: %s\n", key.c_str(), parsed.dump(2).c_str());
    } else {
      std::printf("%s: %s\n", key.c_str(), value.c_str());
    }
  }
  if (!args.Has("eval")) return 0;
  const auto m = model::LoadModel(path);
  std::vector<int> frames;
  const std::string list = args.Get("frames", "8,44");
  for (size_t p = 0; p < list.size();) {
    const size_t comma = std::min(list.find(',', p), list.size());
    frames.push_back(std::stoi(list.substr(p, comma - p)));
    p = comma + 1;
  }
  const auto trials = HeldOutTrials(m->data, args.Get("data", ""));
  const auto eval = model::EvaluateHeldOut(*m, trials, frames);
  std::printf("held-out evaluation (%d trials):\n%s\n", eval.trials, model::ToJson(eval).dump(2).c_str());
  return 0;
}

}  // namespace gazecast::cli
