/* gazecast-cyclone-hands: publishes hand-tracker frames on rt/gazecast/hands with Eclipse Cyclone DDS (type
 * gazecast_msgs::msg::dds_::Hands_), the reverse of the forecast listener: a sensor from another vendor
 * feeding the Fast DDS side. Every value is a known function of the frame index, so a receiver can check
 * the bytes decoded to exactly what was sent:
 *   left[k] = 0.001 * k + frame_index, right[k] = -0.001 * k - frame_index (k = 0..62),
 *   left_confidence = 0.25, right_confidence = 0.75, left_tracked = true, right_tracked = false. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cyclone_common.h"
#include "gazecast_msgs/msg/Hands.h"

#define PROGRAM "gazecast-cyclone-hands"
#define HANDS_TOPIC "rt/gazecast/hands"
#define HISTORY_DEPTH 64 /* the hands_writer profile of config/gazecast_qos.xml */
#define HAND_DIMS 63

static const char* const kUsage =
    "usage: " PROGRAM
    " [--domain N] [--device ID] [--count N] [--rate HZ] [--wait S] [--config FILE]\n"
    "Publishes N frames of a fixed test pattern on " HANDS_TOPIC
    " (gazecast_msgs::msg::dds_::Hands_, reliable,\n"
    "volatile, classic CDR) with Cyclone DDS once a reader matched, then waits for their acknowledgement.\n"
    "  --domain N    DDS domain id; default $ROS_DOMAIN_ID, else 0\n"
    "  --device ID   device_id of every frame; default cyclone-hands\n"
    "  --count N     frames to publish; default 10\n"
    "  --rate HZ     frames a second; default 30\n"
    "  --wait S      give up if no reader matched after S seconds; default 10\n"
    "  --config FILE Cyclone DDS XML; default $CYCLONEDDS_URI if set, else config/cyclonedds_loopback.xml\n"
    "Exit code: 0 when every frame was acknowledged, 1 when no reader matched or acknowledged, 2 on "
    "errors.\n";

struct publisher_options {
  long domain_id;
  const char* device_id;
  long frame_count;
  double rate_hz;
  double wait_seconds;
  const char* config_file;
};

static const char* const kFlags[] = {"--domain", "--device", "--count", "--rate", "--wait", "--config"};

static bool parse_options(int argc, char** argv, struct publisher_options* options) {
  options->domain_id = gazecast_default_domain();
  options->device_id = "cyclone-hands";
  options->frame_count = 10;
  options->rate_hz = 30.0;
  options->wait_seconds = 10.0;
  options->config_file = NULL;
  const char *flag, *value;
  int index = 1, step;
  while ((step = gazecast_next_flag(argc, argv, &index, PROGRAM, kUsage, kFlags,
                                    (int)(sizeof kFlags / sizeof kFlags[0]), &flag, &value)) > 0) {
    bool valid = true;
    if (strcmp(flag, "--domain") == 0)
      valid = gazecast_parse_long(value, 0, 232, &options->domain_id);
    else if (strcmp(flag, "--device") == 0)
      options->device_id = value;
    else if (strcmp(flag, "--count") == 0)
      valid = gazecast_parse_long(value, 1, 1000000, &options->frame_count);
    else if (strcmp(flag, "--rate") == 0)
      valid = gazecast_parse_double(value, 0.1, 10000.0, &options->rate_hz);
    else if (strcmp(flag, "--wait") == 0)
      valid = gazecast_parse_double(value, 0.0, 86400.0, &options->wait_seconds);
    else /* --config */
      options->config_file = value;
    if (!valid) {
      fprintf(stderr, "%s: invalid value '%s' for %s (domain 0..232, count 1..1000000, rate 0.1..10000 Hz)\n",
              PROGRAM, value, flag);
      return false;
    }
  }
  return step == 0;
}

static dds_entity_t create_hands_writer(dds_entity_t participant) {
  const dds_entity_t topic =
      dds_create_topic(participant, &gazecast_msgs_msg_dds__Hands__desc, HANDS_TOPIC, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "%s: cannot create topic %s: %s\n", PROGRAM, HANDS_TOPIC, dds_strretcode(topic));
    return topic;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, HISTORY_DEPTH);
  /* Classic CDR: what Fast DDS 2.9 and ROS 2 read. A writer picks the first representation it offers. */
  const dds_data_representation_id_t representations[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(qos, 1, representations);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) fprintf(stderr, "%s: cannot create the writer: %s\n", PROGRAM, dds_strretcode(writer));
  return writer;
}

static bool wait_for_reader(dds_entity_t writer, double wait_seconds) {
  const double deadline = gazecast_monotonic_seconds() + wait_seconds;
  while (!gazecast_stop_requested) {
    dds_publication_matched_status_t matched;
    if (dds_get_publication_matched_status(writer, &matched) == DDS_RETCODE_OK && matched.current_count > 0) {
      fprintf(stderr, "%s: %u hands reader(s) matched\n", PROGRAM, matched.current_count);
      return true;
    }
    if (gazecast_monotonic_seconds() >= deadline) return false;
    dds_sleepfor(DDS_MSECS(20));
  }
  return false;
}

static void fill_frame(gazecast_msgs_msg_dds__Hands_* frame, const char* device_id, uint32_t frame_index) {
  struct timespec now;
  clock_gettime(CLOCK_REALTIME, &now);
  frame->header.stamp.sec = (int32_t)now.tv_sec;
  frame->header.stamp.nanosec = (uint32_t)now.tv_nsec;
  frame->header.frame_id = "world";
  frame->device_id = (char*)device_id;
  frame->frame_index = frame_index;
  for (int k = 0; k < HAND_DIMS; ++k) {
    frame->left[k] = 0.001 * k + frame_index;
    frame->right[k] = -0.001 * k - frame_index;
  }
  frame->left_tracked = true;
  frame->right_tracked = false;
  frame->left_confidence = 0.25f;
  frame->right_confidence = 0.75f;
}

int main(int argc, char** argv) {
  struct publisher_options options;
  if (!parse_options(argc, argv, &options)) return 2;
  gazecast_install_stop_handlers();

  const dds_entity_t participant =
      gazecast_create_participant(PROGRAM, options.domain_id, options.config_file);
  if (participant < 0) return 2;
  const dds_entity_t writer = create_hands_writer(participant);
  if (writer < 0) {
    dds_delete(DDS_CYCLONEDDS_HANDLE);
    return 2;
  }
  if (!wait_for_reader(writer, options.wait_seconds)) {
    fprintf(stderr, "%s: no hands reader matched within %.1f s\n", PROGRAM, options.wait_seconds);
    dds_delete(DDS_CYCLONEDDS_HANDLE);
    return 1;
  }

  const dds_duration_t frame_period = (dds_duration_t)llround(1e9 / options.rate_hz);
  long written = 0;
  for (long i = 0; i < options.frame_count && !gazecast_stop_requested; ++i) {
    gazecast_msgs_msg_dds__Hands_ frame;
    fill_frame(&frame, options.device_id, (uint32_t)i);
    const dds_return_t result = dds_write(writer, &frame);
    if (result != DDS_RETCODE_OK) {
      fprintf(stderr, "%s: write of frame %ld failed: %s\n", PROGRAM, i, dds_strretcode(result));
      break;
    }
    ++written;
    if (i + 1 < options.frame_count) dds_sleepfor(frame_period);
  }
  const dds_return_t acked = dds_wait_for_acks(writer, DDS_SECS(5));
  fprintf(stderr, "%s: %ld of %ld frame(s) written as device %s; %s\n", PROGRAM, written, options.frame_count,
          options.device_id, acked == DDS_RETCODE_OK ? "all acknowledged" : "not all acknowledged");
  dds_delete(DDS_CYCLONEDDS_HANDLE);
  return written == options.frame_count && acked == DDS_RETCODE_OK ? 0 : 1;
}
