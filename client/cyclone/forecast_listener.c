/* gazecast-cyclone-listener: receives gazecast forecasts with Eclipse Cyclone DDS, the way a ROS 2 node or
 * another vendor's robot sees them (topic rt/gazecast/forecast, type gazecast_msgs::msg::dds_::Forecast_,
 * reliable and transient local), and prints one line per forecast. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cyclone_common.h"
#include "gazecast_msgs/msg/Forecast.h"

#define PROGRAM "gazecast-cyclone-listener"
#define FORECAST_TOPIC "rt/gazecast/forecast"
#define HISTORY_DEPTH 256 /* the forecast_reader profile of config/gazecast_qos.xml */
#define SAMPLES_PER_TAKE 16
#define JOINTS_PER_HAND 21
#define HAND_DIMS (3 * JOINTS_PER_HAND)
#define POSE_DIMS (2 * HAND_DIMS)

static const char* const kUsage =
    "usage: " PROGRAM
    " [--domain N] [--count N] [--timeout S] [--device ID] [--config FILE]\n"
    "Subscribes " FORECAST_TOPIC
    " (gazecast_msgs::msg::dds_::Forecast_, reliable, transient local) with\n"
    "Cyclone DDS and prints one line per forecast.\n"
    "  --domain N    DDS domain id; default $ROS_DOMAIN_ID, else 0\n"
    "  --count N     stop after N forecasts (of --device if given); 0: run until the timeout; default 1\n"
    "  --timeout S   give up after S seconds; default 10\n"
    "  --device ID   count only this device's forecasts (all are printed)\n"
    "  --config FILE Cyclone DDS XML; default $CYCLONEDDS_URI if set, else config/cyclonedds_loopback.xml\n"
    "Exit code: 0 when forecasts came (all N, or at least one by the timeout), 1 when none came,\n"
    "2 on a usage or DDS error.\n";

struct listener_options {
  long domain_id;
  long wanted_forecasts;
  double timeout_seconds;
  const char* device_filter;
  const char* config_file;
};

static const char* const kFlags[] = {"--domain", "--count", "--timeout", "--device", "--config"};

static bool parse_options(int argc, char** argv, struct listener_options* options) {
  options->domain_id = gazecast_default_domain();
  options->wanted_forecasts = 1;
  options->timeout_seconds = 10.0;
  options->device_filter = NULL;
  options->config_file = NULL;
  const char *flag, *value;
  int index = 1, step;
  while ((step = gazecast_next_flag(argc, argv, &index, PROGRAM, kUsage, kFlags,
                                    (int)(sizeof kFlags / sizeof kFlags[0]), &flag, &value)) > 0) {
    bool valid = true;
    if (strcmp(flag, "--domain") == 0)
      valid = gazecast_parse_long(value, 0, 232, &options->domain_id);
    else if (strcmp(flag, "--count") == 0)
      valid = gazecast_parse_long(value, 0, 1000000, &options->wanted_forecasts);
    else if (strcmp(flag, "--timeout") == 0)
      valid = gazecast_parse_double(value, 0.0, 86400.0, &options->timeout_seconds);
    else if (strcmp(flag, "--device") == 0)
      options->device_filter = value;
    else /* --config */
      options->config_file = value;
    if (!valid) {
      fprintf(stderr, "%s: invalid value '%s' for %s (domain 0..232, count 0..1000000, timeout 0..86400 s)\n",
              PROGRAM, value, flag);
      return false;
    }
  }
  return step == 0;
}

static bool pose_is_finite(const gazecast_msgs_msg_dds__HandPose_* pose) {
  for (int i = 0; i < POSE_DIMS; ++i)
    if (!isfinite(pose->joints[i])) return false;
  return true;
}

/* One line per forecast: what a robot needs to act on it, plus the moving hand's predicted end wrist. */
static void print_forecast(const gazecast_msgs_msg_dds__Forecast_* forecast) {
  bool finite = pose_is_finite(&forecast->end_pose);
  for (uint32_t f = 0; f < forecast->frames._length && finite; ++f)
    finite = pose_is_finite(&forecast->frames._buffer[f]);
  const int wrist_offset = forecast->moving_hand == 0 ? 0 : HAND_DIMS; /* joint 0 of the moving hand */
  const double* end_wrist = &forecast->end_pose.joints[wrist_offset];
  printf(
      "forecast device=%s stamp=%d.%09u input_frames=%u frames=%u frame_period=%.4f hand=%s target=%d "
      "p=%.3f ttc=%.3f end_wrist=%.3f,%.3f,%.3f finite=%s model=%s variant=%s latency_ms=%.2f\n",
      forecast->device_id, forecast->header.stamp.sec, forecast->header.stamp.nanosec, forecast->input_frames,
      forecast->frames._length, forecast->frame_period, forecast->moving_hand == 0 ? "left" : "right",
      forecast->target_object_id, forecast->target_probability, forecast->time_to_contact, end_wrist[0],
      end_wrist[1], end_wrist[2], finite ? "yes" : "no", forecast->model_id, forecast->variant,
      forecast->server_latency * 1e3);
  fflush(stdout);
}

static dds_entity_t create_forecast_reader(dds_entity_t participant) {
  const dds_entity_t topic =
      dds_create_topic(participant, &gazecast_msgs_msg_dds__Forecast__desc, FORECAST_TOPIC, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "%s: cannot create topic %s: %s\n", PROGRAM, FORECAST_TOPIC, dds_strretcode(topic));
    return topic;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, HISTORY_DEPTH);
  /* Data representation left at Cyclone's default for a final type (XCDR1 and XCDR2): Fast DDS 2.9 writes
   * classic CDR (XCDR1) and a stricter reader would turn a future change of the writer into a silent
   * mismatch instead of a decoded sample. */
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) fprintf(stderr, "%s: cannot create the reader: %s\n", PROGRAM, dds_strretcode(reader));
  return reader;
}

int main(int argc, char** argv) {
  struct listener_options options;
  if (!parse_options(argc, argv, &options)) return 2;
  gazecast_install_stop_handlers();

  const dds_entity_t participant =
      gazecast_create_participant(PROGRAM, options.domain_id, options.config_file);
  if (participant < 0) return 2;
  const dds_entity_t reader = create_forecast_reader(participant);
  if (reader < 0) {
    dds_delete(DDS_CYCLONEDDS_HANDLE);
    return 2;
  }
  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t read_condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, read_condition, reader);
  fprintf(stderr, "%s: listening on %s, domain %ld, for %ld forecast(s)%s%s, at most %.1f s\n", PROGRAM,
          FORECAST_TOPIC, options.domain_id, options.wanted_forecasts, options.device_filter ? " of " : "",
          options.device_filter ? options.device_filter : "", options.timeout_seconds);

  long received = 0, counted = 0;
  int32_t matched_writers = 0;
  const double deadline = gazecast_monotonic_seconds() + options.timeout_seconds;
  while (!gazecast_stop_requested && (options.wanted_forecasts == 0 || counted < options.wanted_forecasts)) {
    const double remaining = deadline - gazecast_monotonic_seconds();
    if (remaining <= 0.0) break;
    /* Short waits, so that a stop signal is seen promptly. */
    const double wait_seconds = remaining < 0.1 ? remaining : 0.1;
    dds_waitset_wait(waitset, NULL, 0, DDS_SECS(wait_seconds));

    dds_subscription_matched_status_t matched;
    if (dds_get_subscription_matched_status(reader, &matched) == DDS_RETCODE_OK &&
        matched.current_count != (uint32_t)matched_writers) {
      matched_writers = (int32_t)matched.current_count;
      fprintf(stderr, "%s: %d forecast writer(s) matched\n", PROGRAM, matched_writers);
    }

    void* samples[SAMPLES_PER_TAKE] = {NULL};
    dds_sample_info_t infos[SAMPLES_PER_TAKE];
    const dds_return_t taken = dds_take(reader, samples, infos, SAMPLES_PER_TAKE, SAMPLES_PER_TAKE);
    if (taken < 0) {
      fprintf(stderr, "%s: take failed: %s\n", PROGRAM, dds_strretcode(taken));
      break;
    }
    for (dds_return_t i = 0; i < taken; ++i) {
      if (!infos[i].valid_data) continue;
      const gazecast_msgs_msg_dds__Forecast_* forecast = samples[i];
      print_forecast(forecast);
      ++received;
      if (options.device_filter == NULL || strcmp(forecast->device_id, options.device_filter) == 0) ++counted;
    }
    if (taken > 0) dds_return_loan(reader, samples, taken);
  }

  const bool complete = options.wanted_forecasts > 0 && counted >= options.wanted_forecasts;
  fprintf(stderr, "%s: %s; %ld forecast(s) received, %ld counted\n", PROGRAM,
          complete                  ? "done"
          : gazecast_stop_requested ? "stopped"
                                    : "timed out",
          received, counted);
  dds_delete(DDS_CYCLONEDDS_HANDLE);
  return counted > 0 ? 0 : 1;
}
