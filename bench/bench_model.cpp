// Speed of the default model on one core: time per forecast at 8 and 44 input frames (full horizon), its
// FLOP count and the fraction of the core's peak, frozen for inference (as served) and as training holds it
// (the general matrix product, the baseline); one reach as served, with and without the device's memory;
// several devices' decoding steps, one after another and in one pass; the one-row kernel against where its
// weights sit (L2 or beyond); training throughput of both stages.
//   bench_model [MODEL]   (default: models/gazecast-default.safetensors of the source tree)
// Peak = cpu MHz (/proc/cpuinfo) × FLOPs per cycle: 64 for AVX-512 (two 512-bit FMA pipes, single
// precision), 32 for AVX2 + FMA (two 256-bit FMA pipes), 8 for the SSE2 code a build without -march flags
// emits (4-wide add and multiply pipes). Heap allocations per forecast are counted (allocation_count.hpp).
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_count.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/model/kernels.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/predict/learned_predictor.hpp"
#include "gazecast/predict/served_predictor.hpp"
#include "gazecast/train/trainer.hpp"

namespace {

using namespace gazecast;

std::string g_model_path = GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors";

struct CpuPeak {
  double mhz = 0;
  bool avx2_fma = false;
};

CpuPeak ReadCpu() {
  std::ifstream in("/proc/cpuinfo");
  CpuPeak p;
  std::string line;
  while (std::getline(in, line)) {
    if (p.mhz == 0 && line.rfind("cpu MHz", 0) == 0) p.mhz = std::stod(line.substr(line.find(':') + 1));
    if (line.rfind("flags", 0) == 0)
      p.avx2_fma = line.find(" avx2") != std::string::npos && line.find(" fma") != std::string::npos;
  }
  return p;
}

const std::vector<Trial>& Trials() {
  static const std::vector<Trial> trials = synth::GenerateSubject(14, synth::SynthOptions{});
  return trials;
}

// As served: the model frozen for inference, its weights kept transposed for the small-batch kernel.
LearnedPredictor& Predictor() {
  static auto predictor = LoadLearnedPredictor(g_model_path);
  return *predictor;
}

// The baseline in the same run: the model as training holds it, every product a general matrix product.
LearnedPredictor& UnfrozenPredictor() {
  static LearnedPredictor predictor(
      std::shared_ptr<const model::ForecastModel>(model::LoadModel(g_model_path)));
  return predictor;
}

// Heap allocations and bytes per iteration of the timed loop since `before`, where they are counted.
void CountAllocations(benchmark::State& state, const std::optional<bench::AllocationCount>& before,
                      double units_per_iteration = 1) {
  const std::optional<bench::AllocationCount> after = bench::AllocationsSoFar();
  if (!before || !after) return;
  const double iterations = static_cast<double>(state.iterations()) * units_per_iteration;
  state.counters["allocations"] = static_cast<double>(after->allocations - before->allocations) / iterations;
  state.counters["kB_allocated"] = static_cast<double>(after->bytes - before->bytes) / 1e3 / iterations;
}

void RunForecasts(benchmark::State& state, LearnedPredictor& predictor) {
  const int frames = static_cast<int>(state.range(0));
  const Trial& trial = Trials()[0];
  const PredictorInput input = TrialWindow(trial, DetectedOnset(trial, predictor.Model().onset), frames);
  const CodeForecast codes = predictor.Run(input).codes;
  const std::optional<bench::AllocationCount> before = bench::AllocationsSoFar();
  for (auto _ : state) benchmark::DoNotOptimize(predictor.Predict(input));
  CountAllocations(state, before);
  const double flops = predictor.Flops(static_cast<int>(codes.input_codes.size()),
                                       static_cast<int>(codes.predicted_codes.size()));
  const CpuPeak cpu = ReadCpu();
  state.counters["predicted_codes"] = static_cast<double>(codes.predicted_codes.size());
  state.counters["MFLOP"] = flops / 1e6;
  state.counters["GFLOPS"] = benchmark::Counter(flops / 1e9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_GFLOPS_avx512"] = cpu.mhz * 1e-3 * 64;
  state.counters["peak_GFLOPS_avx2"] = cpu.mhz * 1e-3 * 32;
  state.counters["peak_GFLOPS_sse2"] = cpu.mhz * 1e-3 * 8;
}

void BM_Forecast(benchmark::State& state) {
  RunForecasts(state, Predictor());
}
BENCHMARK(BM_Forecast)->Arg(8)->Arg(44)->Unit(benchmark::kMillisecond);

void BM_ForecastGeneralProduct(benchmark::State& state) {
  RunForecasts(state, UnfrozenPredictor());
}
BENCHMARK(BM_ForecastGeneralProduct)->Arg(8)->Arg(44)->Unit(benchmark::kMillisecond);

// A forecast that never predicts End before the horizon, whatever the model says: the worst case.
void BM_ForecastFullHorizonFlops(benchmark::State& state) {
  auto& predictor = Predictor();
  const int horizon_codes = (predictor.MaxHorizonFrames() + 3) / 4;
  for (auto _ : state) benchmark::DoNotOptimize(horizon_codes);
  state.counters["MFLOP_44in_full_horizon"] = predictor.Flops(11, horizon_codes) / 1e6;
}
BENCHMARK(BM_ForecastFullHorizonFlops)->Iterations(1);

// The encoder's part when a 44-frame input follows a 40-frame one, as a device's next code arrives:
// encoding all 44 frames (0), or from the encoder's trace of the 40 (1, VqVae::EncodeFrom; the same codes,
// tests/test_model_vqvae.cpp), the trace restored outside the timing.
void BM_EncodeNextCode(benchmark::State& state) {
  const model::ForecastModel& m = Predictor().Model();
  const Trial& trial = Trials()[0];
  const NetworkInput in = Predictor().Tokenise(TrialWindow(trial, DetectedOnset(trial, m.onset), 44));
  const model::ConstMatMap<float> longer = in.pose_features.Output();
  model::EncoderTrace<float> shorter;
  std::vector<int> codes;
  m.vqvae->EncodeFrom(longer.topRows(40), 0, &shorter, &codes);
  const bool from_trace = state.range(0) == 1;
  for (auto _ : state) {
    if (from_trace) {
      state.PauseTiming();
      model::EncoderTrace<float> trace = shorter;
      state.ResumeTiming();
      m.vqvae->EncodeFrom(longer, 40, &trace, &codes);
      benchmark::DoNotOptimize(codes);
    } else {
      benchmark::DoNotOptimize(m.vqvae->Encode(longer));
    }
  }
}
BENCHMARK(BM_EncodeNextCode)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One reach as the server forecasts it: every 2 frames from 8 to 44 input frames, the served predictor,
// without (0) and with (1) the device's memory of its previous forecast, (2) with the memory through
// PredictEach, one request a call, as the server's worker calls it for a lone device, (3) two devices'
// reaches, each with its memory, in one PredictEach a step, as the worker takes two due devices together,
// and (4) as 2 with one memory from reach to reach, as the worker forecasts a device's reach after reach.
// Time per forecast.
void BM_ServedReach(benchmark::State& state) {
  static const ServedPredictor served(
      std::shared_ptr<const model::ForecastModel>(model::LoadModelForInference(g_model_path)));
  const bool remember = state.range(0) >= 1, through_each = state.range(0) >= 2;
  const bool one_memory = state.range(0) == 4;
  const size_t devices = state.range(0) == 3 ? 2 : 1;
  const Trial& trial = Trials()[0];
  const int onset = DetectedOnset(trial, served.Model().onset);
  std::vector<PredictorInput> inputs;
  for (int n = 8; n <= 44; n += 2) inputs.push_back(TrialWindow(trial, onset, n));
  std::vector<std::unique_ptr<ForecastMemory>> memories(devices);
  std::vector<ForecastRequest> requests(devices);
  const std::optional<bench::AllocationCount> before = bench::AllocationsSoFar();
  for (auto _ : state) {
    for (auto& memory : memories)
      if (!one_memory || !memory) memory = remember ? served.NewMemory() : nullptr;  // a new device
    for (const PredictorInput& input : inputs) {
      if (!through_each) {
        benchmark::DoNotOptimize(served.PredictReusing(input, memories[0].get()));
        continue;
      }
      for (size_t d = 0; d < devices; ++d) requests[d] = {&input, memories[d].get()};
      served.PredictEach(requests, [](size_t, const ForecastResult& result) {
        if (!result.error.empty()) throw std::runtime_error(result.error);
        benchmark::DoNotOptimize(result.forecast);
      });
    }
  }
  CountAllocations(state, before, static_cast<double>(devices));  // per reach of a device
  const int64_t forecasts = state.iterations() * static_cast<int64_t>(inputs.size() * devices);
  state.SetItemsProcessed(forecasts);
  // Forecasts made by every run of this argument in this process, the runs that choose the iteration count
  // included: what bench/allocation_sites.sh divides a heap trace by.
  static std::map<int64_t, int64_t> made;
  state.counters["forecasts_in_all_runs"] = static_cast<double>(made[state.range(0)] += forecasts);
  if (const auto* kept = dynamic_cast<const NetworkMemory*>(memories[0].get())) {
    state.counters["networks_reused"] =
        static_cast<double>(kept->Reused()) / static_cast<double>(kept->Reused() + kept->Computed());
    state.counters["prefix_tokens_reused_per_computed"] =
        static_cast<double>(kept->PrefixTokensReused()) / static_cast<double>(kept->Computed());
  }
}
BENCHMARK(BM_ServedReach)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);

// The decoding steps of several devices' forecasts, each device's own Step one after another (0) or one
// StepEach for all (1): five steps after two observed codes, as an 8-frame forecast decodes. Time per
// device; the same logits either way (tests/test_model_generator.cpp).
void BM_DecodingSteps(benchmark::State& state) {
  const model::Generator<float>& gen = *Predictor().Model().generator;
  const int devices = static_cast<int>(state.range(0));
  const bool together = state.range(1) == 1;
  const Trial& trial = Trials()[0];
  const NetworkInput in =
      Predictor().Tokenise(TrialWindow(trial, DetectedOnset(trial, Predictor().Model().onset), 8));
  const std::vector<int> observed = Predictor().Model().vqvae->Encode(in.pose_features.Output());
  const model::Mat<float> held = in.gaze_features.Output().bottomRows(1);
  const std::vector<int> codes = {3, 14, 15, 92, 65};
  model::Mat<float> logits;
  model::DecodeState<float> prefix = gen.Begin(in.object_features, &logits);
  gen.Extend(observed, in.gaze_features.Output(), &prefix);
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<model::DecodeState<float>> decodings(static_cast<size_t>(devices), prefix);
    std::vector<model::DecodeState<float>*> all;
    for (auto& d : decodings) all.push_back(&d);
    const model::Mat<float> held_rows = held.replicate(devices, 1);
    state.ResumeTiming();
    for (int code : codes) {
      if (together) {
        benchmark::DoNotOptimize(
            gen.StepEach(std::vector<int>(static_cast<size_t>(devices), code), held_rows, all));
      } else {
        for (auto* d : all) benchmark::DoNotOptimize(gen.Step(code, held, d));
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * devices);
}
BENCHMARK(BM_DecodingSteps)
    ->ArgsProduct({{1, 2, 4, 8, 16}, {0, 1}})
    ->ArgNames({"devices", "together"})
    ->Unit(benchmark::kMicrosecond);

// The one-row kernel of a decoding step, a 128-input × 512-output map (a transformer MLP's first layer) from
// its transposed weights, cycling over `matrices` such maps: 1 (256 KiB, stays in L2), 12 (3 MiB, about a
// step's transformer weights) or 48 (12 MiB). Bytes per second: the weights streamed.
void BM_OneRowKernel(benchmark::State& state) {
  constexpr int kIn = 128, kOut = 512;
  const int matrices = static_cast<int>(state.range(0));
  const size_t size = static_cast<size_t>(kIn) * kOut;
  std::vector<float> weights(size * static_cast<size_t>(matrices)), x(kIn), bias(kOut), y(kOut);
  for (size_t i = 0; i < weights.size(); ++i)
    weights[i] = static_cast<float>((i * 2654435761u) % 1000) * 1e-3f;
  for (int i = 0; i < kIn; ++i) x[static_cast<size_t>(i)] = 0.01f * static_cast<float>(i);
  int next = 0;
  for (auto _ : state) {
    model::kernels::AffineTransposed(x.data(), 1, kIn, weights.data() + size * static_cast<size_t>(next),
                                     kOut, kOut, bias.data(), y.data());
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
    next = (next + 1) % matrices;
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(size * sizeof(float)));
}
BENCHMARK(BM_OneRowKernel)->Arg(1)->Arg(12)->Arg(48)->ArgName("matrices");

struct TrainingSetup {
  std::unique_ptr<model::ForecastModel> model;
  std::vector<train::PreparedTrial> trials;
};

TrainingSetup& Setup() {
  static TrainingSetup s = [] {
    TrainingSetup t;
    t.model = model::LoadModel(g_model_path);
    t.trials = train::PrepareTrials(Trials(), t.model->onset);
    return t;
  }();
  return s;
}

void BM_TrainVqVae(benchmark::State& state) {
  auto& s = Setup();
  train::TrainOptions o;
  o.vq_steps = 10;
  o.progress = nullptr;
  for (auto _ : state) train::TrainVqVae(s.model.get(), s.trials, o);
  state.SetItemsProcessed(state.iterations() * o.vq_steps * o.vq_batch * o.vq_window);  // frames
}
BENCHMARK(BM_TrainVqVae)->Unit(benchmark::kMillisecond);

void BM_TrainGenerator(benchmark::State& state) {
  auto& s = Setup();
  train::TrainOptions o;
  o.generator_steps = 10;
  o.progress = nullptr;
  o.log_every = 10;
  double tokens_per_second = 0;
  for (auto _ : state)
    tokens_per_second = train::TrainGenerator(s.model.get(), s.trials, {}, o)["tokens_per_second"];
  state.counters["tokens_per_second_in_loop"] = tokens_per_second;
}
BENCHMARK(BM_TrainGenerator)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 1) g_model_path = argv[1];
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
