// One forecast's network input and the C++ result, for bench/pytorch_peer.py: the features the networks
// are fed, the codes they chose, every decoded frame (canonical, m), and on the calling thread the time of
// the networks alone (encoder, transformer, decoder: what the peer computes) and of a whole learned
// forecast (input pipeline and world frames too). Run it pinned to one core.
//   bench_peer_case [--model FILE] [--frames 8,44] [--repeats N] --out FILE
#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/cli/program.hpp"
#include "gazecast/core/data_paths.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/predict/learned_predictor.hpp"

namespace gazecast::bench {
namespace {

struct PeerCaseArgs {
  std::string model = DefaultModelPath();
  std::vector<int> frames = {8, 44};
  int repeats = 200;
  std::string out;
};

template <class M>
nlohmann::json Rows(const M& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::vector<double> row(static_cast<size_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c) row[static_cast<size_t>(c)] = static_cast<double>(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

struct Timing {
  double median_ms = 0, min_ms = 0;
};

template <class Work>
Timing Time(const Work& work, int repeats) {
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front()};
}

int WritePeerCase(const PeerCaseArgs& a) {
  const auto predictor = LoadLearnedPredictor(a.model);
  const Trial trial = synth::GenerateSubject(14, synth::SynthOptions{}).front();
  const int onset = DetectedOnset(trial, predictor->Model().onset);
  nlohmann::json cases = nlohmann::json::array();
  for (int frames : a.frames) {
    const PredictorInput input = TrialWindow(trial, onset, frames);
    const NetworkInput in = predictor->Tokenise(input);
    const LearnedForecast f = predictor->Run(input);
    const NetworkOutput networks_out = predictor->RunNetworks(in);
    const Timing networks = Time(
        [&] {
          if (predictor->RunNetworks(in).decoded.rows == 0) throw std::runtime_error("nothing decoded");
        },
        a.repeats);
    const Timing whole = Time(
        [&] {
          if (predictor->Run(input).forecast.frames.empty()) throw std::runtime_error("empty forecast");
        },
        a.repeats);
    cases.push_back({{"frames", static_cast<int>(input.frames.size())},
                     {"pose_features", Rows(in.pose_features.Output())},
                     {"gaze_features", Rows(in.gaze_features.Output())},
                     {"object_features", Rows(in.object_features)},
                     {"input_codes", f.codes.input_codes},
                     {"predicted_codes", f.codes.predicted_codes},
                     {"ended", f.codes.ended},
                     {"decoded_canonical_m", Rows(networks_out.decoded.Output())},
                     {"cpp_networks_median_ms", networks.median_ms},
                     {"cpp_networks_min_ms", networks.min_ms},
                     {"cpp_forecast_median_ms", whole.median_ms},
                     {"cpp_forecast_min_ms", whole.min_ms},
                     {"repeats", a.repeats}});
    std::printf(
        "bench_peer_case: %d frames: %zu input + %zu predicted codes, C++ median: networks %.3f ms, forecast "
        "%.3f ms\n",
        frames, f.codes.input_codes.size(), f.codes.predicted_codes.size(), networks.median_ms,
        whole.median_ms);
  }
  std::ofstream out(a.out);
  out << nlohmann::json{{"model", a.model}, {"cases", cases}}.dump() << "\n";
  if (!out) throw std::runtime_error("cannot write " + a.out);
  return 0;
}

}  // namespace
}  // namespace gazecast::bench

int main(int argc, char** argv) {
  gazecast::bench::PeerCaseArgs a;
  CLI::App app{"One learned forecast's network input, its C++ result and time, for bench/pytorch_peer.py.",
               "bench_peer_case"};
  app.add_option("--model", a.model, "model file")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--frames", a.frames, "input lengths, one case each")
      ->delimiter(',')
      ->check(CLI::Range(4, 400))
      ->capture_default_str();
  app.add_option("--repeats", a.repeats, "timed forecasts per case")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--out", a.out, "JSON file to write")->required();
  return gazecast::cli::RunProgram(app, argc, argv, [&] { return gazecast::bench::WritePeerCase(a); });
}
