#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gazecast/eval/model_evaluation.hpp"
#include "gazecast/model/model_file.hpp"
#include "model_data.hpp"

namespace gazecast::tool {
namespace {

struct InfoArgs {
  std::string model, data;
  bool eval = false;
  std::vector<int> frames = {8, 44};
};

int Info(const InfoArgs& a) {
  for (const auto& [key, value] : model::ReadModelMetadata(a.model)) {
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
  if (!a.eval) return 0;
  const auto m = model::LoadModel(a.model);
  const auto trials = HeldOutTrials(m->data, a.data);
  const auto eval = eval::EvaluateModel(*m, trials, a.frames);
  std::printf("held-out evaluation (%d trials):\n%s\n", eval.trials, eval::ToJson(eval).dump(2).c_str());
  return 0;
}

}  // namespace

Command AddInfo(CLI::App& tool) {
  auto a = std::make_shared<InfoArgs>();
  CLI::App* app = tool.add_subcommand(
      "info", "Prints a model file's metadata (architecture, normalisation, variant, data, metrics).");
  app->add_option("MODEL", a->model, "model file")->required()->check(CLI::ExistingFile);
  app->add_flag("--eval", a->eval, "measure it again on the held-out subjects its data description names");
  app->add_option("--data", a->data, "with --eval: the data set folder to take those subjects from")
      ->check(CLI::ExistingDirectory);
  app->add_option("--frames", a->frames, "with --eval: input lengths")
      ->delimiter(',')
      ->check(CLI::Range(4, 400))
      ->capture_default_str();
  return {app, [a](const std::string&) { return Info(*a); }};
}

}  // namespace gazecast::tool
