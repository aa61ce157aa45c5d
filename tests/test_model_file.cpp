// The safetensors model file: a round trip keeps every weight and the metadata; damaged files are refused
// with a message that says what is wrong.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gazecast/model/model_file.hpp"

namespace gazecast::model {
namespace {

std::unique_ptr<ForecastModel> TinyModel() {
  VqConfig vq;
  vq.width = 8, vq.code_dim = 4, vq.codes = 6, vq.res_depth = 1;
  GeneratorConfig gen;
  gen.dim = 8, gen.heads = 2, gen.layers = 1, gen.fusion = Fusion::kConv;
  auto m = ForecastModel::Create(vq, gen, 3);
  m->normalizer.pose_mean.setLinSpaced(kPoseDims, -1.0, 1.0);
  m->normalizer.point_std = {0.1, 0.2, 0.3};
  m->id = "tiny";
  m->data = {{"source", "synthetic"}};
  m->metrics = {{"loss", 0.5}};
  m->onset.onset_speed = 0.15;
  m->frame_rate = 60;
  m->serving.fitted = true;
  m->serving.schedules.assign(m->serving.length_edges.size(), {});
  m->serving.schedules[1][static_cast<int>(GazeAgreement::kAgrees)][0][1] = {
      {0.4, 0.3, 0.2, 0.1}, {0.1, 0.2, 0.3, 0.4}, 6};
  m->serving.ood_threshold_m = 0.07;
  m->serving.calibration = {0.5, 1.0, 2.0, -1.0, 0.25, -3.0};
  return m;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gazecast_model_file_" + name)).string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Rewrites the header of a valid file with `edit` applied, keeping the tensor bytes.
std::string EditHeader(const std::string& bytes, const std::function<void(nlohmann::json*)>& edit) {
  uint64_t n = 0;
  for (int b = 0; b < 8; ++b) n |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[b])) << (8 * b);
  nlohmann::json header = nlohmann::json::parse(bytes.substr(8, n));
  edit(&header);
  const std::string text = header.dump();
  std::string out;
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<char>((text.size() >> (8 * b)) & 0xff));
  return out + text + bytes.substr(8 + n);
}

void ExpectRefused(const std::string& path, const std::string& needle) {
  try {
    LoadModel(path);
    ADD_FAILURE() << "loaded a damaged file; expected an error containing '" << needle << "'";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ModelFile, RoundTripKeepsWeightsAndMetadata) {
  const auto m = TinyModel();
  const std::string path = TempPath("roundtrip.safetensors");
  SaveModel(*m, path);
  const auto back = LoadModel(path);
  EXPECT_EQ(back->vqvae->arena().values(), m->vqvae->arena().values());
  EXPECT_EQ(back->generator->arena().values(), m->generator->arena().values());
  EXPECT_EQ(back->normalizer.pose_mean, m->normalizer.pose_mean);
  EXPECT_EQ(back->normalizer.point_std, m->normalizer.point_std);
  EXPECT_EQ(back->generator_config.fusion, Fusion::kConv);
  EXPECT_EQ(back->vq_config.codes, 6);
  EXPECT_EQ(back->id, "tiny");
  EXPECT_EQ(back->metrics["loss"], 0.5);
  EXPECT_EQ(back->onset, m->onset);
  EXPECT_EQ(back->frame_rate, 60.0);
  EXPECT_TRUE(back->serving.fitted);
  EXPECT_EQ(back->serving.Schedule(12, GazeAgreement::kAgrees, false, true),
            (BlendSchedule{{0.4, 0.3, 0.2, 0.1}, {0.1, 0.2, 0.3, 0.4}, 6}));
  EXPECT_EQ(back->serving.Schedule(12, GazeAgreement::kAgrees, false, false), BlendSchedule{});
  EXPECT_EQ(back->serving.ood_threshold_m, 0.07);
  EXPECT_EQ(back->serving.calibration, m->serving.calibration);
  const auto meta = ReadModelMetadata(path);
  EXPECT_EQ(meta.at("variant"), "conv");
  EXPECT_EQ(meta.at("format"), kModelFormat);
  EXPECT_TRUE(nlohmann::json::parse(meta.at("architecture")).contains("vqvae"));
  std::filesystem::remove(path);
}

// Served models are frozen (weights kept transposed for the small-batch kernel, read-only): they compute
// what the model computed before, and refuse to be changed.
TEST(ModelFile, AModelFrozenForInferenceComputesWhatItDidAndIsReadOnly) {
  const std::string path = TempPath("frozen.safetensors");
  SaveModel(*TinyModel(), path);
  const std::unique_ptr<const ForecastModel> trainable = LoadModel(path),
                                             frozen = LoadModelForInference(path);
  std::filesystem::remove(path);
  Rng rng(9);
  Mat<float> poses(24, kPoseFeatureDims), objects(3, kObjectFeatureDims), gaze(2, kGazeFeatureDims);
  for (Mat<float>* m : {&poses, &objects, &gaze})
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = static_cast<float>(rng.Normal(0.0, 1.0));
  const std::vector<int> codes = trainable->vqvae->Encode(poses);
  EXPECT_EQ(frozen->vqvae->Encode(poses), codes);
  EXPECT_LT((frozen->vqvae->Decode(codes) - trainable->vqvae->Decode(codes)).cwiseAbs().maxCoeff(), 1e-5);
  Mat<float> logits_trainable, logits_frozen;
  DecodeState<float> a = trainable->generator->Begin(objects, &logits_trainable);
  DecodeState<float> b = frozen->generator->Begin(objects, &logits_frozen);
  EXPECT_LT((logits_frozen - logits_trainable).cwiseAbs().maxCoeff(), 1e-5);
  logits_trainable = trainable->generator->Extend({codes[0], codes[1]}, gaze, &a);
  logits_frozen = frozen->generator->Extend({codes[0], codes[1]}, gaze, &b);
  EXPECT_LT((logits_frozen - logits_trainable).cwiseAbs().maxCoeff(), 1e-5);
  auto& writable = const_cast<ForecastModel&>(*frozen);
  EXPECT_THROW(writable.generator->arena().values(), std::logic_error);
  EXPECT_NO_THROW(const_cast<ForecastModel&>(*trainable).generator->arena().values());
}

TEST(ModelFile, RefusesDamagedFiles) {
  const auto m = TinyModel();
  const std::string good = TempPath("good.safetensors"), bad = TempPath("bad.safetensors");
  SaveModel(*m, good);
  const std::string bytes = Slurp(good);

  Spit(bad, bytes.substr(0, 5));
  ExpectRefused(bad, "truncated");
  Spit(bad, bytes.substr(0, bytes.size() - 10));
  ExpectRefused(bad, "truncated");
  std::string broken = bytes;
  broken[9] = '#';
  Spit(bad, broken);
  ExpectRefused(bad, "bad header");
  Spit(bad, EditHeader(bytes, [](nlohmann::json* h) { h->erase("gen.head.weight"); }));
  ExpectRefused(bad, "missing tensor gen.head.weight");
  Spit(bad, EditHeader(bytes, [](nlohmann::json* h) { (*h)["vq.enc.in.bias"]["shape"] = {9}; }));
  ExpectRefused(bad, "wrong shape");
  Spit(bad, EditHeader(bytes, [](nlohmann::json* h) { (*h)["__metadata__"]["format"] = "other"; }));
  ExpectRefused(bad, "not a gazecast-model-3 file");
  Spit(bad,
       EditHeader(bytes, [](nlohmann::json* h) { (*h)["__metadata__"]["format"] = "gazecast-model-2"; }));
  ExpectRefused(bad, "a gazecast-model-2 file (canonical z at the world's z = 0");
  Spit(bad, EditHeader(bytes, [](nlohmann::json* h) { (*h)["__metadata__"].erase("architecture"); }));
  ExpectRefused(bad, "architecture");
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace gazecast::model
