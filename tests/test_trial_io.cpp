#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/synth/generator.hpp"

namespace gazecast {
namespace {

Trial SyntheticTrial() {
  synth::SynthOptions options;
  options.seed = 7;
  return synth::GenerateTrial(synth::MakeSubject(0, options.seed), 0, "pick_bottle", 0, options);
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gazecast_test_" + name)).string();
}

// Edits a valid trial's JSON, then expects the loader to reject it naming `field`.
void ExpectRejected(const std::function<void(nlohmann::json&)>& edit, const std::string& field) {
  nlohmann::json doc = nlohmann::json::parse(TrialToJsonText(SyntheticTrial()));
  edit(doc);
  try {
    TrialFromJsonText(doc.dump(), "bad.trial.json");
    FAIL() << "accepted a trial with a bad " << field;
  } catch (const TrialFormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.trial.json"), std::string::npos) << what;
    EXPECT_NE(what.find(field), std::string::npos) << what;
  }
}

TEST(TrialIo, WriteThenReadGivesBackExactlyTheSameNumbers) {
  const Trial original = SyntheticTrial();
  const std::string path = TempPath("roundtrip.trial.json");
  WriteTrial(original, path);
  const Trial loaded = ReadTrial(path);
  std::filesystem::remove(path);

  EXPECT_EQ(loaded.subject, original.subject);
  EXPECT_EQ(loaded.motion, original.motion);
  EXPECT_EQ(loaded.hands, original.hands);
  EXPECT_EQ(loaded.frame_rate, original.frame_rate);
  EXPECT_EQ(loaded.target_ids, original.target_ids);
  EXPECT_EQ(loaded.contact_frame, original.contact_frame);
  ASSERT_EQ(loaded.objects.size(), original.objects.size());
  for (size_t i = 0; i < original.objects.size(); ++i) {
    EXPECT_EQ(loaded.objects[i].id, original.objects[i].id);
    EXPECT_EQ(loaded.objects[i].label, original.objects[i].label);
    ASSERT_EQ(loaded.objects[i].keypoints.size(), original.objects[i].keypoints.size());
    for (size_t k = 0; k < original.objects[i].keypoints.size(); ++k)
      EXPECT_TRUE(loaded.objects[i].keypoints[k] == original.objects[i].keypoints[k]);
  }
  ASSERT_EQ(loaded.frames.size(), original.frames.size());
  for (size_t i = 0; i < original.frames.size(); ++i) {
    const Frame &a = original.frames[i], &b = loaded.frames[i];
    EXPECT_EQ(a.t, b.t);
    EXPECT_TRUE(a.joints == b.joints) << "frame " << i;  // bitwise-equal doubles, not approximately
    EXPECT_TRUE(a.gaze == b.gaze) << "frame " << i;
    EXPECT_EQ(a.tracked[0], b.tracked[0]);
    EXPECT_EQ(a.tracked[1], b.tracked[1]);
    EXPECT_EQ(a.gaze_valid, b.gaze_valid);
  }
}

TEST(TrialIo, RejectsMissingField) {
  ExpectRejected([](nlohmann::json& d) { d.erase("contact_frame"); }, "contact_frame");
  ExpectRejected([](nlohmann::json& d) { d["frames"][3].erase("gaze"); }, "frames[3].gaze");
}

TEST(TrialIo, RejectsWrongLength) {
  ExpectRejected([](nlohmann::json& d) { d["frames"][2]["joints"].erase(0); }, "frames[2].joints");
  ExpectRejected([](nlohmann::json& d) { d["frames"][0]["gaze"].push_back(1.0); }, "frames[0].gaze");
  ExpectRejected([](nlohmann::json& d) { d["objects"][0]["keypoints"] = nlohmann::json::array(); },
                 "objects[0].keypoints");
}

TEST(TrialIo, RejectsNaN) {
  // JSON has no NaN: nlohmann writes it as null, which is how it arrives in a file.
  ExpectRejected([](nlohmann::json& d) { d["frames"][5]["joints"][17] = NAN; }, "frames[5].joints[17]");
  ExpectRejected([](nlohmann::json& d) { d["frames"][1]["t"] = nullptr; }, "frames[1].t");
}

TEST(TrialIo, RejectsNonMonotonicTime) {
  ExpectRejected([](nlohmann::json& d) { d["frames"][4]["t"] = d["frames"][3]["t"]; }, "frames[4].t");
}

TEST(TrialIo, RejectsBadReferencesAndVersions) {
  ExpectRejected([](nlohmann::json& d) { d["targets"] = {99}; }, "targets");
  ExpectRejected([](nlohmann::json& d) { d["contact_frame"] = 100000; }, "contact_frame");
  ExpectRejected([](nlohmann::json& d) { d["version"] = 2; }, "version");
  ExpectRejected([](nlohmann::json& d) { d["hands"] = "three"; }, "hands");
}

TEST(TrialIo, RejectsFileThatIsNotJson) {
  const std::string path = TempPath("broken.trial.json");
  std::ofstream(path) << "{\"format\": \"gazecast-trial\", ";
  EXPECT_THROW(
      {
        try {
          ReadTrial(path);
        } catch (const TrialFormatError& e) {
          EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
          throw;
        }
      },
      TrialFormatError);
  std::filesystem::remove(path);
}

TEST(TrialIo, DatasetFolderLoadsSortedTrialFilesOnly) {
  const std::string dir = TempPath("dataset");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Trial t = SyntheticTrial();
  WriteTrial(t, dir + "/" + TrialFileName(t, 1));
  WriteTrial(t, dir + "/" + TrialFileName(t, 0));
  std::ofstream(dir + "/dataset.json") << "{}";
  const auto files = ListTrialFiles(dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_LT(files[0], files[1]);
  EXPECT_EQ(LoadDataset(dir).size(), 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazecast
