// Where `gazecast train`, `gazecast eval` and `gazecast info --eval` get their trials: a data set folder or
// synthetic subjects generated in memory, split into training and held-out subjects.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast::tool {

struct SubjectSplit {
  std::vector<Trial> train, validation, held_out;
  std::vector<std::string> extra_train_subjects;  // the names of the extra subjects among train, validation
  nlohmann::json description;                     // stored in the model file's "data" metadata
};

// Where the trials come from, as `gazecast train` and `gazecast eval` take it: --data, --subjects,
// --synth-seed, --train-subjects.
struct DataSource {
  std::string data_dir;  // empty: synthetic subjects
  int subjects = 15;
  long synth_seed = 1;
  int extra_train_subjects = 0;  // more synthetic subjects, for training only
};
void AddDataSourceOptions(CLI::App* app, DataSource* source);

// `data_dir` empty: `subjects` synthetic subjects of seed `synth_seed`. The last `held_out` subjects (in
// name order) are held out. `extra_train_subjects` more synthetic subjects of the same seed (indices
// `subjects`, `subjects` + 1, …, named S16, S17, … for 15) join the training side only; the held-out set
// stays what `subjects` alone gives, so it never changes with the amount of training data. The last
// `validation` subjects of the training side (in the order their trials come) become the validation set.
SubjectSplit LoadSplit(const std::string& data_dir, int subjects, long synth_seed, int held_out,
                       int extra_train_subjects = 0, int validation = 0);
// The held-out trials a model's data description names.
std::vector<Trial> HeldOutTrials(const nlohmann::json& description, const std::string& data_dir_override);

}  // namespace gazecast::tool
