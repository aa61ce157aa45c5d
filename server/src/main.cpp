// gazecast-server: subscribes rt/gazecast/{gaze,hands,objects}, publishes rt/gazecast/{forecast,status}.
#include <cstdio>

#include "gazecast/cli/dds_options.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/cli/stop_signals.hpp"
#include "gazecast/predict/predictor_factory.hpp"
#include "prediction_server.hpp"

int main(int argc, char** argv) {
  namespace cli = gazecast::cli;
  namespace server = gazecast::server;
  std::string config_file, qos_file, model;
  int domain = 0;
  gazecast::dds::DdsOptions dds;
  CLI::App app{
      "The prediction server: subscribes rt/gazecast/{gaze,hands,objects}, publishes "
      "rt/gazecast/{forecast,status}. Stops cleanly on SIGINT or SIGTERM and prints its counters.",
      "gazecast-server"};
  app.add_option("--config", config_file,
                 "server settings (JSON, docs/service.md); default: built-in defaults")
      ->check(CLI::ExistingFile);
  auto* qos = app.add_option("--qos", qos_file,
                             "Fast DDS XML profiles; default: the config's qos_file, else "
                             "$FASTRTPS_DEFAULT_PROFILES_FILE, else the installed gazecast_qos.xml")
                  ->check(CLI::ExistingFile);
  auto* domain_option =
      app.add_option("--domain", domain, "DDS domain id (overrides the config)")->check(CLI::Range(0, 232));
  auto* model_option =
      app.add_option("--model", model,
                     "predictor (overrides the config): default (the shipped model, $GAZECAST_MODEL "
                     "overrides), constant-velocity or a model file");
  cli::AddSecurityOptions(app, &dds, "server");
  return cli::RunProgram(app, argc, argv, [&] {
    server::ServerConfig config;
    if (!config_file.empty()) config = server::LoadServerConfig(config_file);
    if (domain_option->count()) config.domain_id = domain;
    if (model_option->count()) config.model = model;
    if (qos->count()) config.qos_file = qos_file;
    dds.domain_id = config.domain_id;
    dds.qos_file = config.qos_file;

    const auto& stop = cli::StopRequested();
    auto predictor = gazecast::MakePredictor(config.model);
    const gazecast::OnsetConfig tracker = gazecast::AtFrameRate(config.onset, config.frame_rate);
    if (const gazecast::OnsetConfig* trained = predictor->TrainedOnset();
        trained && !(gazecast::AtFrameRate(*trained, config.frame_rate) == tracker))
      std::fprintf(
          stderr,
          "gazecast-server: warning: the reach tracker settings (%s) differ from the ones the model was "
          "trained with (%s, at this frame rate); its windows will start elsewhere than in training\n",
          gazecast::ToJson(tracker).dump().c_str(),
          gazecast::ToJson(gazecast::AtFrameRate(*trained, config.frame_rate)).dump().c_str());
    if (const int least = predictor->MinInputFramesAt(config.frame_rate); config.min_input_frames < least)
      std::fprintf(
          stderr,
          "gazecast-server: warning: min_input_frames %d is fewer than the model needs at %g Hz (%d); "
          "forecasts of fewer frames are skipped\n",
          config.min_input_frames, config.frame_rate, least);
    server::PredictionServer server(config, std::move(predictor), dds);
    std::fprintf(stderr, "gazecast-server: '%s' on domain %d, model %s\n", config.server_id.c_str(),
                 config.domain_id, config.model.c_str());
    server.Run(stop);
    const auto totals = server.Totals();
    std::printf(
        "gazecast-server: stopped; %llu samples accepted, %llu rejected, %llu clock jumps, %llu forecasts\n",
        static_cast<unsigned long long>(totals.accepted), static_cast<unsigned long long>(totals.rejected),
        static_cast<unsigned long long>(totals.clock_jumps),
        static_cast<unsigned long long>(totals.forecasts));
    return 0;
  });
}
