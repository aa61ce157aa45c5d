// The `gazecast` tool as a user runs it: a real process, real files.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gazecast/core/trial_io.hpp"

namespace {

namespace fs = std::filesystem;

struct ProcessResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

ProcessResult Gazecast(const std::string& args) {
  const std::string command = std::string(GAZECAST_BIN_DIR) + "/gazecast " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gazecast_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliTest, SynthIsDeterministicAndStatsSummarisesIt) {
  const std::string a = (dir_ / "a").string(), b = (dir_ / "b").string();
  ASSERT_EQ(Gazecast("synth --out " + a + " --seed 5 --subjects 2 --quiet").exit_code, 0);
  ASSERT_EQ(Gazecast("synth --out " + b + " --seed 5 --subjects 2 --quiet").exit_code, 0);
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    ++files;
    EXPECT_EQ(ReadFile(entry.path()), ReadFile(fs::path(b) / entry.path().filename())) << entry.path();
  }
  EXPECT_EQ(files, 2u * 31u + 1u);  // trials plus dataset.json

  const ProcessResult stats = Gazecast("stats " + a + " --json");
  ASSERT_EQ(stats.exit_code, 0) << stats.output;
  const auto summary = nlohmann::json::parse(stats.output);
  EXPECT_EQ(summary["trials"], 62);
  EXPECT_EQ(summary["subjects"], 2);
  EXPECT_EQ(summary["trials_per_motion"]["write_on_paper"], 2);
  EXPECT_EQ(summary["trials_per_motion"]["pick_bottle"], 10);
  for (const char* key : {"reach_duration_s", "peak_wrist_speed_mps", "gaze_lead_s", "bone_length_spread_m"})
    for (const char* field : {"median", "min", "max"}) EXPECT_TRUE(summary[key][field].is_number()) << key;
}

TEST_F(CliTest, StatsNamesTheBadFileAndField) {
  const std::string d = (dir_ / "d").string();
  ASSERT_EQ(Gazecast("synth --out " + d + " --seed 5 --subjects 1 --quiet").exit_code, 0);
  const fs::path victim = fs::path(d) / "S01_pick_pen_02.trial.json";
  std::string text = ReadFile(victim);
  text.replace(text.find("\"contact_frame\""), 15, "\"contact_frome\"");
  std::ofstream(victim, std::ios::binary) << text;
  const ProcessResult stats = Gazecast("stats " + d);
  EXPECT_EQ(stats.exit_code, 1);
  EXPECT_NE(stats.output.find("S01_pick_pen_02.trial.json: contact_frame: missing field"), std::string::npos)
      << stats.output;
}

TEST_F(CliTest, BadArgumentsAreExplained) {
  EXPECT_EQ(Gazecast("").exit_code, 2);
  const ProcessResult unknown = Gazecast("fly");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown command 'fly'"), std::string::npos);
  const ProcessResult bad_seed = Gazecast("synth --out " + dir_.string() + " --seed lots");
  EXPECT_EQ(bad_seed.exit_code, 2);
  EXPECT_NE(bad_seed.output.find("gazecast synth: --seed: expected an integer, got 'lots'"),
            std::string::npos)
      << bad_seed.output;
  const ProcessResult bad_list =
      Gazecast("info " + std::string(GAZECAST_BIN_DIR) + "/gazecast --eval --frames 8,x");
  EXPECT_EQ(bad_list.exit_code, 2);
  EXPECT_NE(bad_list.output.find("--frames"), std::string::npos) << bad_list.output;
  const ProcessResult bad_choice = Gazecast("train --out m --fusion sideways");
  EXPECT_EQ(bad_choice.exit_code, 2);
  EXPECT_NE(bad_choice.output.find("--fusion: sideways not in {linear,conv,sum,none}"), std::string::npos)
      << bad_choice.output;
  const ProcessResult missing = Gazecast("synth --seed 3");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("--out is required"), std::string::npos) << missing.output;
  const ProcessResult help = Gazecast("synth --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--subjects"), std::string::npos) << help.output;
}

TEST_F(CliTest, EvaluateMeasuresAModelOnAFolderBesideTheRules) {
  const std::string model = (dir_ / "m.safetensors").string(), data = (dir_ / "d").string();
  const std::string out = (dir_ / "eval").string();
  fs::create_directories(dir_);
  const ProcessResult trained = Gazecast("train --quick --out " + model);
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  EXPECT_NE(trained.output.find("served"), std::string::npos) << trained.output;
  ASSERT_EQ(Gazecast("synth --out " + data + " --seed 7 --subjects 1 --quiet").exit_code, 0);
  const ProcessResult r =
      Gazecast("evaluate " + model + " --data " + data + " --frames 8,16,60 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(fs::path(out) / "results.json"));
  EXPECT_EQ(j["trials"], 31);
  for (const char* method :
       {"served", "learned", "constant_velocity", "gaze_reach", "served_part_timed_reach",
        "served_part_goal_reach", "served_part_learned_reach"})
    for (const char* n : {"8", "16"}) {
      const auto& row = j["methods"][method][n];
      EXPECT_GT(row["trials"].get<int>(), 0) << method << " " << n;
      EXPECT_GT(row["end_pose_error_m"].get<double>(), 0) << method << " " << n;
      EXPECT_GT(row["average_error_m"].get<double>(), 0) << method << " " << n;
    }
  EXPECT_FALSE(j["methods"]["served"].contains("60"))
      << "no reach lasts 60 frames after onset: the length is absent";
  for (const char* file : {"table.md", "errors.png", "reliability.png"})
    EXPECT_GT(fs::file_size(fs::path(out) / file), 100u) << file;
  EXPECT_NE(ReadFile(fs::path(out) / "table.md").find("ECE"), std::string::npos);
  const auto& onsets = j.at("onsets");
  EXPECT_EQ(onsets.at("reference"), data);
  for (const char* tracker : {"model", "fixed_thresholds"}) {
    const auto& a = onsets.at(tracker);
    EXPECT_EQ(a.at("trials"), 31) << tracker;
    EXPECT_GT(a.at("on_time").get<int>(), 31 * 3 / 4) << tracker;
  }
  EXPECT_NE(ReadFile(fs::path(out) / "table.md").find("## Onsets"), std::string::npos);
  const ProcessResult missing = Gazecast("evaluate " + model + " --data " + (dir_ / "nowhere").string());
  EXPECT_EQ(missing.exit_code, 2);

  // A reference folder with a copy of every trial gives what the trials as their own reference give.
  const fs::path copy = dir_ / "copy", copy_out = dir_ / "eval-copy";
  fs::copy(data, copy);
  const ProcessResult against_copy =
      Gazecast("evaluate " + model + " --data " + data + " --onset-reference " + copy.string() +
               " --frames 8 --out " + copy_out.string());
  ASSERT_EQ(against_copy.exit_code, 0) << against_copy.output;
  const auto copy_onsets = nlohmann::json::parse(ReadFile(copy_out / "results.json")).at("onsets");
  EXPECT_EQ(copy_onsets.at("reference"), copy.string());
  EXPECT_EQ(copy_onsets.at("model"), onsets.at("model"));
  EXPECT_EQ(copy_onsets.at("fixed_thresholds"), onsets.at("fixed_thresholds"));

  const ProcessResult no_folder =
      Gazecast("evaluate " + model + " --data " + data + " --onset-reference " + (dir_ / "nowhere").string());
  EXPECT_EQ(no_folder.exit_code, 2) << no_folder.output;

  const fs::path partial = dir_ / "partial";  // a reference folder that lacks one of the trials
  fs::create_directories(partial);
  const auto files = gazecast::ListTrialFiles(data);
  for (size_t i = 1; i < files.size(); ++i) fs::copy_file(files[i], partial / fs::path(files[i]).filename());
  const ProcessResult unpaired = Gazecast("evaluate " + model + " --data " + data + " --onset-reference " +
                                          partial.string() + " --frames 8");
  EXPECT_EQ(unpaired.exit_code, 1);
  EXPECT_NE(
      unpaired.output.find("--onset-reference: no " + (partial / fs::path(files[0]).filename()).string()),
      std::string::npos)
      << unpaired.output;

  // Another seed's trials have the same file names but are other recordings.
  const fs::path other = dir_ / "other-seed";
  ASSERT_EQ(Gazecast("synth --out " + other.string() + " --seed 8 --subjects 1 --quiet").exit_code, 0);
  const ProcessResult other_trials = Gazecast("evaluate " + model + " --data " + data +
                                              " --onset-reference " + other.string() + " --frames 8");
  EXPECT_EQ(other_trials.exit_code, 1);
  EXPECT_NE(other_trials.output.find("is not a recording of " + files[0] + ": "), std::string::npos)
      << other_trials.output;
}

}  // namespace
