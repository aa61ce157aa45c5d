#include <cstdio>
#include <exception>

#include "gazecast/cli_args.hpp"
#include "gazecast/predict/predictor_factory.hpp"
#include "gazecast/stop_signals.hpp"
#include "prediction_server.hpp"

namespace {

constexpr const char* kUsage =
    "usage: gazecast-server [--config FILE] [--qos FILE] [--domain N] [--model "
    "default|constant-velocity|FILE]\n"
    "Subscribes rt/gazecast/{gaze,hands,objects}, publishes rt/gazecast/{forecast,status}.\n"
    "  --config FILE  server settings (JSON, docs/service.md); default: built-in defaults\n"
    "  --qos FILE     Fast DDS XML profiles; default: $FASTRTPS_DEFAULT_PROFILES_FILE, else "
    "config/gazecast_qos.xml\n"
    "  --domain N     DDS domain id (overrides the config)\n"
    "  --model M      predictor (overrides the config); default: the shipped model ($GAZECAST_MODEL "
    "overrides)\n"
    "Stops cleanly on SIGINT or SIGTERM and prints its counters.\n";

}  // namespace

int main(int argc, char** argv) {
  return gazecast::RunProgram("gazecast-server", [&] {
    const gazecast::Args args(argc, argv, {"config", "qos", "domain", "model"}, {"help"});
    if (args.Has("help")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    gazecast::server::ServerConfig config;
    if (args.Has("config")) config = gazecast::server::LoadServerConfig(args.Require("config"));
    config.domain_id = static_cast<int>(args.GetInt("domain", config.domain_id));
    config.model = args.Get("model", config.model);
    gazecast::dds::DdsOptions dds;
    dds.domain_id = config.domain_id;
    dds.qos_file = args.Get("qos", config.qos_file);

    const auto& stop = gazecast::StopRequested();
    gazecast::server::PredictionServer server(config, gazecast::MakePredictor(config.model), dds);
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
