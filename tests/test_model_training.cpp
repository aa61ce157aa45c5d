// A short training run on two synthetic subjects: both losses fall, the same seed gives the same model,
// and the trained model forecasts through the Predictor interface.
#include <gtest/gtest.h>

#include <iostream>

#include "gazecast/data/synth/generator.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/predict/learned_predictor.hpp"
#include "gazecast/train/goal_trainer.hpp"
#include "gazecast/train/trainer.hpp"

namespace gazecast::train {
namespace {

using namespace model;

struct TrainedRun {
  std::unique_ptr<ForecastModel> model;
  nlohmann::json vq, gen;
};

std::vector<Trial> Subjects(int count) {
  synth::SynthOptions o;
  std::vector<Trial> trials;
  for (int s = 0; s < count; ++s)
    for (auto& t : synth::GenerateSubject(s, o)) trials.push_back(std::move(t));
  return trials;
}

TrainedRun Train(const std::vector<PreparedTrial>& train, int steps) {
  VqConfig vq;
  vq.width = 32, vq.code_dim = 16, vq.codes = 32, vq.res_depth = 1;
  GeneratorConfig gen;
  gen.dim = 16, gen.heads = 2, gen.layers = 1;
  TrainOptions o;
  o.vq_steps = o.generator_steps = steps;
  o.vq_batch = o.generator_batch = 4;
  o.vq_window = 32;
  o.warmup_steps = 3;
  o.progress = nullptr;
  TrainedRun r;
  r.model = ForecastModel::Create(vq, gen, o.seed);
  FitNormalizer(r.model.get(), train);
  o.log_every = steps / 3;
  r.vq = TrainVqVae(r.model.get(), train, o);
  r.gen = TrainGenerator(r.model.get(), train, {}, o);
  return r;
}

TEST(ModelTraining, LossesFallAndTheSameSeedGivesTheSameModel) {
  const auto trials = Subjects(1);
  const auto train = PrepareTrials(trials, OnsetConfig{});
  const TrainedRun after = Train(train, 450);
  // Mean loss over the last third of the steps against the first third.
  std::cout << "last / first third of the losses: VQ-VAE "
            << after.vq["final_loss"].get<double>() / after.vq["first_loss"].get<double>() << ", generator "
            << after.gen["final_loss"].get<double>() / after.gen["first_loss"].get<double>() << "\n";
  EXPECT_LT(after.vq["final_loss"].get<double>(), 0.8 * after.vq["first_loss"].get<double>());
  EXPECT_LT(after.gen["final_loss"].get<double>(), 0.8 * after.gen["first_loss"].get<double>());
  const TrainedRun again = Train(train, 450);
  EXPECT_EQ(again.model->vqvae->arena().values(), after.model->vqvae->arena().values());
  EXPECT_EQ(again.model->generator->arena().values(), after.model->generator->arena().values());

  const LearnedPredictor predictor(std::shared_ptr<const ForecastModel>(after.model.get(), [](auto*) {}));
  PredictorInput input;
  const Trial& t = trials.front();
  input.objects = t.objects;
  for (int f = 0; f < 10; ++f) input.frames.push_back(t.frames[f]);
  input.frames[3].tracked[0] = false;  // an untracked hand holds its last values
  input.frames[3].joints.head(kHandDims).setZero();
  const Forecast forecast = predictor.Predict(input);
  ASSERT_FALSE(forecast.frames.empty());
  EXPECT_LE(static_cast<int>(forecast.frames.size()), predictor.MaxHorizonFrames());
  EXPECT_TRUE(forecast.end_pose.allFinite());
  EXPECT_EQ(forecast.end_pose, forecast.frames.back());
  EXPECT_NEAR(forecast.time_to_contact, forecast.frames.size() / input.frame_rate, 1e-12);
  EXPECT_GE(forecast.target_probability, 0.0);
  EXPECT_LE(forecast.target_probability, 1.0);
  bool known_target = false;
  for (const auto& o : t.objects) known_target |= o.id == forecast.target_object_id;
  EXPECT_TRUE(known_target);
  input.frames.resize(3);
  EXPECT_THROW(predictor.Predict(input), std::invalid_argument);
}

TEST(ModelTraining, TheGoalNetworkPlacesThePalmNearerThanTheObjectCentre) {
  const auto trials = Subjects(6);
  std::vector<Trial> train_trials(trials.begin(), trials.begin() + 5 * 31),
      test_trials(trials.begin() + 5 * 31, trials.end());
  const auto train = PrepareTrials(train_trials, OnsetConfig{}),
             held_out = PrepareTrials(test_trials, OnsetConfig{});
  TrainedRun run = Train(train, 6);
  TrainOptions o;
  o.goal_steps = 600;
  o.goal_batch = 32;
  o.warmup_steps = 20;
  o.log_every = 100;
  o.augment.SetAll(false);  // what is tested is learning; augmenting every sample costs minutes under ASan
  const nlohmann::json m = TrainGoalNet(run.model.get(), train, held_out, o);
  EXPECT_LT(m["final_loss"].get<double>(), 0.7 * m["first_loss"].get<double>());
  const auto& h = m["held_out"];
  EXPECT_GT(h["windows"].get<int>(), 20);
  EXPECT_LT(h["goal_palm_error_m"].get<double>(), 0.9 * h["object_centre_palm_error_m"].get<double>())
      << h.dump();
  // Saved and loaded with the model.
  const std::string path = ::testing::TempDir() + "/gazecast_goal.safetensors";
  SaveModel(*run.model, path);
  const auto back = LoadModel(path);
  ASSERT_TRUE(back->goal_net);
  EXPECT_EQ(back->goal_net->arena().values(), run.model->goal_net->arena().values());
}

TEST(ModelTraining, HeldOutLossAveragesOnlyTheSequencesItMeasured) {
  const auto prepared = PrepareTrials(Subjects(1), OnsetConfig{});
  TrainedRun run = Train(prepared, 6);
  const PreparedTrial& fits = prepared.front();
  PreparedTrial too_long = fits;  // its sequence from lead before onset to contact exceeds the position table
  too_long.trial.contact_frame = fits.onset + 4 * run.model->generator_config.max_tokens;
  const nlohmann::json one = HeldOutGeneratorLoss(run.model.get(), {fits});
  const nlohmann::json with_skipped = HeldOutGeneratorLoss(run.model.get(), {fits, too_long});
  EXPECT_EQ(one["held_out_sequences"], 1);
  EXPECT_EQ(with_skipped["held_out_sequences"], 1);
  EXPECT_GT(one["held_out_loss"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(with_skipped["held_out_loss"].get<double>(), one["held_out_loss"].get<double>());
  EXPECT_FALSE(HeldOutGeneratorLoss(run.model.get(), {too_long}).contains("held_out_loss"));
}

}  // namespace
}  // namespace gazecast::train
