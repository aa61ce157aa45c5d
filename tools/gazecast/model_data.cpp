#include "model_data.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/synth/generator.hpp"

namespace gazecast::tool {

namespace {

std::vector<Trial> LoadTrials(const std::string& data_dir, int subjects, long synth_seed) {
  if (!data_dir.empty()) return LoadDataset(data_dir);
  synth::SynthOptions options;
  options.seed = static_cast<uint64_t>(synth_seed);
  options.subjects = subjects;
  std::vector<Trial> trials;
  for (int s = 0; s < subjects; ++s)
    for (auto& t : synth::GenerateSubject(s, options)) trials.push_back(std::move(t));
  return trials;
}

}  // namespace

SubjectSplit LoadSplit(const std::string& data_dir, int subjects, long synth_seed, int held_out,
                       int extra_train_subjects, int validation) {
  if (extra_train_subjects > 0 && !data_dir.empty())
    throw std::invalid_argument("--train-subjects needs synthetic data (no --data)");
  const std::vector<Trial> trials = LoadTrials(data_dir, subjects, synth_seed);
  std::set<std::string> names;
  for (const auto& t : trials) names.insert(t.subject);
  if (static_cast<int>(names.size()) <= held_out)
    throw std::invalid_argument("need more subjects (" + std::to_string(names.size()) + ") than held out (" +
                                std::to_string(held_out) + ")");
  std::vector<std::string> ordered(names.begin(), names.end());
  const std::set<std::string> held(ordered.end() - held_out, ordered.end());
  SubjectSplit split;
  for (const auto& t : trials) (held.count(t.subject) ? split.held_out : split.train).push_back(t);
  if (extra_train_subjects > 0) {
    synth::SynthOptions options;
    options.seed = static_cast<uint64_t>(synth_seed);
    options.subjects = subjects + extra_train_subjects;
    for (int s = subjects; s < subjects + extra_train_subjects; ++s)
      for (auto& t : synth::GenerateSubject(s, options)) {
        if (held.count(t.subject))
          throw std::logic_error("extra training subject " + t.subject + " is held out");
        if (split.extra_train_subjects.empty() || split.extra_train_subjects.back() != t.subject)
          split.extra_train_subjects.push_back(t.subject);
        split.train.push_back(std::move(t));
      }
  }
  std::vector<std::string> train_order;
  for (const auto& t : split.train)
    if (std::find(train_order.begin(), train_order.end(), t.subject) == train_order.end())
      train_order.push_back(t.subject);
  if (validation > 0) {
    if (static_cast<int>(train_order.size()) <= validation)
      throw std::invalid_argument("need more training subjects (" + std::to_string(train_order.size()) +
                                  ") than validation ones (" + std::to_string(validation) + ")");
    const std::set<std::string> kept(train_order.end() - validation, train_order.end());
    std::vector<Trial> rest;
    for (auto& t : split.train) (kept.count(t.subject) ? split.validation : rest).push_back(std::move(t));
    split.train = std::move(rest);
    split.description["validation_subjects"] = std::vector<std::string>(kept.begin(), kept.end());
  }
  split.description["source"] = data_dir.empty() ? "synthetic" : data_dir;
  split.description.update({{"train_trials", split.train.size()},
                            {"validation_trials", split.validation.size()},
                            {"held_out_trials", split.held_out.size()},
                            {"held_out_subjects", std::vector<std::string>(held.begin(), held.end())}});
  if (data_dir.empty())
    split.description["synth_seed"] = synth_seed, split.description["subjects"] = subjects,
    split.description["extra_train_subjects"] = extra_train_subjects;
  return split;
}

std::vector<Trial> HeldOutTrials(const nlohmann::json& d, const std::string& data_dir_override) {
  const auto held = d.at("held_out_subjects").get<std::vector<std::string>>();
  std::string dir = data_dir_override;
  if (dir.empty() && d.at("source") != "synthetic") dir = d.at("source").get<std::string>();
  const std::vector<Trial> trials =
      dir.empty() ? LoadTrials("", d.at("subjects").get<int>(), d.at("synth_seed").get<long>())
                  : LoadDataset(dir);
  std::vector<Trial> out;
  for (const auto& t : trials)
    if (std::find(held.begin(), held.end(), t.subject) != held.end()) out.push_back(t);
  return out;
}

void AddDataSourceOptions(CLI::App* app, DataSource* source) {
  app->add_option("--data", source->data_dir, "a data set folder (default: synthetic subjects)")
      ->check(CLI::ExistingDirectory);
  app->add_option("--subjects", source->subjects, "synthetic subjects")
      ->check(CLI::Range(2, 99))
      ->capture_default_str();
  app->add_option("--synth-seed", source->synth_seed, "seed of the synthetic subjects")
      ->capture_default_str();
  app->add_option("--train-subjects", source->extra_train_subjects,
                  "more synthetic subjects of the same seed (S16, S17, ... for 15) for training only")
      ->check(CLI::Range(0, 900))
      ->capture_default_str();
}

}  // namespace gazecast::tool
