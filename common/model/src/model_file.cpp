#include "gazecast/model/model_file.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

namespace gazecast::model {

namespace {

constexpr uint64_t kMaxHeaderBytes = 100 * 1000 * 1000;

nlohmann::json NormalizerToJson(const Normalizer& n) {
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  return {{"pose_mean", vec(n.pose_mean)},
          {"pose_std", vec(n.pose_std)},
          {"point_mean", vec(n.point_mean)},
          {"point_std", vec(n.point_std)}};
}

Eigen::VectorXd VectorFrom(const nlohmann::json& j, const char* key, int size) {
  const auto v = j.at(key).get<std::vector<double>>();
  if (static_cast<int>(v.size()) != size)
    throw ModelFileError(std::string("normalisation ") + key + ": expected " + std::to_string(size) +
                         " values");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
}

template <class S>
void AddTensors(const std::string& prefix, const ParamArena<S>& arena, nlohmann::json* header,
                uint64_t* offset) {
  for (const auto& p : arena.params()) {
    const uint64_t bytes = p.size * sizeof(float);
    (*header)[prefix + p.name] = {
        {"dtype", "F32"}, {"shape", p.shape}, {"data_offsets", {*offset, *offset + bytes}}};
    *offset += bytes;
  }
}

void AppendLittleEndian(const std::vector<float>& values, std::string* out) {
  static_assert(sizeof(float) == 4, "F32 tensors need 4-byte floats");
  for (float v : values) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    for (int b = 0; b < 4; ++b) out->push_back(static_cast<char>((bits >> (8 * b)) & 0xff));
  }
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ParsedFile {
  nlohmann::json header;
  std::map<std::string, std::string> metadata;
  const char* data = nullptr;
  uint64_t data_size = 0;
};

ParsedFile Parse(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 8) throw ModelFileError(path + ": truncated (no 8-byte header length)");
  uint64_t header_size = 0;
  for (int b = 0; b < 8; ++b)
    header_size |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[b])) << (8 * b);
  if (header_size > kMaxHeaderBytes || 8 + header_size > bytes.size())
    throw ModelFileError(path + ": truncated or bad header length (" + std::to_string(header_size) +
                         " bytes)");
  ParsedFile f;
  try {
    f.header = nlohmann::json::parse(bytes.substr(8, header_size));
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(path + ": bad header: " + e.what());
  }
  if (!f.header.is_object()) throw ModelFileError(path + ": bad header: not a JSON object");
  if (f.header.contains("__metadata__")) {
    for (const auto& [key, value] : f.header["__metadata__"].items()) {
      if (!value.is_string())
        throw ModelFileError(path + ": bad header: metadata '" + key + "' is not a string");
      f.metadata[key] = value.get<std::string>();
    }
  }
  f.data = bytes.data() + 8 + header_size;
  f.data_size = bytes.size() - 8 - header_size;
  return f;
}

template <class S>
void LoadTensors(const std::string& path, const ParsedFile& f, const std::string& prefix,
                 ParamArena<S>* arena) {
  for (const auto& p : arena->params()) {
    const std::string name = prefix + p.name;
    if (!f.header.contains(name)) throw ModelFileError(path + ": missing tensor " + name);
    const auto& t = f.header[name];
    try {
      if (t.at("dtype") != "F32") throw ModelFileError(path + ": tensor " + name + ": dtype must be F32");
      if (t.at("shape").get<std::vector<int>>() != p.shape)
        throw ModelFileError(path + ": tensor " + name + ": wrong shape " + t.at("shape").dump() +
                             ", expected " + nlohmann::json(p.shape).dump());
      const auto range = t.at("data_offsets").get<std::vector<uint64_t>>();
      if (range.size() != 2 || range[1] < range[0] || range[1] - range[0] != p.size * 4)
        throw ModelFileError(path + ": tensor " + name + ": data_offsets do not match its shape");
      if (range[1] > f.data_size)
        throw ModelFileError(path + ": truncated: tensor " + name + " runs past the end");
      const unsigned char* src = reinterpret_cast<const unsigned char*>(f.data + range[0]);
      for (size_t i = 0; i < p.size; ++i) {
        uint32_t bits = 0;
        for (int b = 0; b < 4; ++b) bits |= static_cast<uint32_t>(src[4 * i + b]) << (8 * b);
        float v;
        std::memcpy(&v, &bits, 4);
        arena->values()[p.offset + i] = static_cast<S>(v);
      }
    } catch (const nlohmann::json::exception& e) {
      throw ModelFileError(path + ": tensor " + name + ": bad entry: " + e.what());
    }
  }
}

const std::string& Require(const std::string& path, const std::map<std::string, std::string>& m,
                           const std::string& key) {
  auto it = m.find(key);
  if (it == m.end()) throw ModelFileError(path + ": bad header: metadata lacks '" + key + "'");
  return it->second;
}

}  // namespace

void SaveModel(const ForecastModel& model, const std::string& path) {
  nlohmann::json header;
  uint64_t offset = 0;
  AddTensors("vq.", model.vqvae->arena(), &header, &offset);
  AddTensors("gen.", model.generator->arena(), &header, &offset);
  if (model.goal_net) AddTensors("goal.", model.goal_net->arena(), &header, &offset);
  const nlohmann::json architecture = {
      {"vqvae", ToJson(model.vq_config)},
      {"generator", ToJson(model.generator_config)},
      {"lead_frames", model.lead_frames},
      {"max_horizon_frames", model.max_horizon_frames},
      {"frame_rate", model.frame_rate},
      {"onset", ToJson(model.onset)},
      {"goal_net",
       model.goal_net ? nlohmann::json{{"hidden", model.goal_net->hidden()}} : nlohmann::json(nullptr)}};
  header["__metadata__"] = {{"format", kModelFormat},
                            {"model_id", model.id},
                            {"architecture", architecture.dump()},
                            {"normalisation", NormalizerToJson(model.normalizer).dump()},
                            {"variant", ToString(model.generator_config.fusion)},
                            {"serving", ToJson(model.serving).dump()},
                            {"data", model.data.dump()},
                            {"metrics", model.metrics.dump()}};
  std::string header_text = header.dump();
  while ((8 + header_text.size()) % 8 != 0) header_text.push_back(' ');  // keeps tensors 8-byte aligned
  std::string bytes;
  const uint64_t n = header_text.size();
  for (int b = 0; b < 8; ++b) bytes.push_back(static_cast<char>((n >> (8 * b)) & 0xff));
  bytes += header_text;
  AppendLittleEndian(model.vqvae->arena().values(), &bytes);
  AppendLittleEndian(model.generator->arena().values(), &bytes);
  if (model.goal_net) AppendLittleEndian(model.goal_net->arena().values(), &bytes);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw ModelFileError(path + ": cannot write");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw ModelFileError(path + ": write failed");
}

std::map<std::string, std::string> ReadModelMetadata(const std::string& path) {
  const std::string bytes = ReadAll(path);
  return Parse(path, bytes).metadata;
}

std::unique_ptr<ForecastModel> LoadModel(const std::string& path) {
  return ParseModel(ReadAll(path), path);
}

std::unique_ptr<ForecastModel> LoadModelForInference(const std::string& path) {
  auto m = LoadModel(path);
  m->FreezeForInference();
  return m;
}

std::unique_ptr<ForecastModel> ParseModel(const std::string& bytes, const std::string& path) {
  const ParsedFile f = Parse(path, bytes);
  const std::string& format = Require(path, f.metadata, "format");
  if (format == "gazecast-model-1")
    throw ModelFileError(path +
                         ": a gazecast-model-1 file (world-frame inputs), which this version no longer "
                         "runs; retrain it (scripts/train-default-model.sh makes the shipped one)");
  if (format == "gazecast-model-2")
    throw ModelFileError(
        path +
        ": a gazecast-model-2 file (canonical z at the world's z = 0, not at the table), which "
        "this version no longer runs; retrain it (scripts/train-default-model.sh makes the "
        "shipped one)");
  if (format != kModelFormat)
    throw ModelFileError(path + ": not a " + std::string(kModelFormat) + " file (format '" + format + "')");
  std::unique_ptr<ForecastModel> m;
  try {
    const auto arch = nlohmann::json::parse(Require(path, f.metadata, "architecture"));
    m = ForecastModel::Create(VqConfigFromJson(arch.at("vqvae")),
                              GeneratorConfigFromJson(arch.at("generator")), 0);
    m->lead_frames = arch.at("lead_frames");
    m->max_horizon_frames = arch.at("max_horizon_frames");
    m->frame_rate = arch.value("frame_rate", 30.0);  // files before it was written were all trained at 30
    if (!(m->frame_rate > 0 && m->frame_rate <= 1000))
      throw std::invalid_argument("frame_rate must be in (0, 1000] Hz");
    m->onset = OnsetConfigFromJson(arch.at("onset"));
    if (arch.contains("goal_net") && !arch.at("goal_net").is_null())
      m->goal_net = std::make_unique<GoalNet<float>>(arch.at("goal_net").at("hidden").get<int>(), 0);
    m->serving = ServingParamsFromJson(nlohmann::json::parse(Require(path, f.metadata, "serving")));
    const auto norm = nlohmann::json::parse(Require(path, f.metadata, "normalisation"));
    m->normalizer.pose_mean = VectorFrom(norm, "pose_mean", kPoseDims);
    m->normalizer.pose_std = VectorFrom(norm, "pose_std", kPoseDims);
    m->normalizer.point_mean = VectorFrom(norm, "point_mean", 3);
    m->normalizer.point_std = VectorFrom(norm, "point_std", 3);
    m->data = nlohmann::json::parse(Require(path, f.metadata, "data"));
    m->metrics = nlohmann::json::parse(Require(path, f.metadata, "metrics"));
    m->id = Require(path, f.metadata, "model_id");
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(path + ": bad header: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ModelFileError(path + ": bad header: " + e.what());
  }
  LoadTensors(path, f, "vq.", &m->vqvae->arena());
  LoadTensors(path, f, "gen.", &m->generator->arena());
  if (m->goal_net) LoadTensors(path, f, "goal.", &m->goal_net->arena());
  return m;
}

}  // namespace gazecast::model
