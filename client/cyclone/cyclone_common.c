#include "cyclone_common.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

volatile sig_atomic_t gazecast_stop_requested = 0;

static void on_stop_signal(int signal_number) {
  (void)signal_number;
  gazecast_stop_requested = 1;
}

void gazecast_install_stop_handlers(void) {
  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, NULL);
  sigaction(SIGTERM, &action, NULL);
}

bool gazecast_parse_long(const char* text, long min, long max, long* value) {
  if (text == NULL || *text == '\0') return false;
  char* end = NULL;
  errno = 0;
  const long parsed = strtol(text, &end, 10);
  if (errno != 0 || *end != '\0' || parsed < min || parsed > max) return false;
  *value = parsed;
  return true;
}

bool gazecast_parse_double(const char* text, double min, double max, double* value) {
  if (text == NULL || *text == '\0') return false;
  char* end = NULL;
  errno = 0;
  const double parsed = strtod(text, &end);
  if (errno != 0 || *end != '\0' || !isfinite(parsed) || parsed < min || parsed > max) return false;
  *value = parsed;
  return true;
}

int gazecast_next_flag(int argc, char** argv, int* index, const char* program, const char* usage,
                       const char* const* known, int known_count, const char** flag, const char** value) {
  if (*index >= argc) return 0;
  *flag = argv[*index];
  if (strcmp(*flag, "--help") == 0 || strcmp(*flag, "-h") == 0) {
    fputs(usage, stdout);
    exit(0);
  }
  bool is_known = false;
  for (int k = 0; k < known_count; ++k)
    if (strcmp(*flag, known[k]) == 0) is_known = true;
  if (!is_known) {
    fprintf(stderr, "%s: unknown option %s\n%s", program, *flag, usage);
    return -1;
  }
  if (*index + 1 >= argc) {
    fprintf(stderr, "%s: %s needs a value\n", program, *flag);
    return -1;
  }
  *value = argv[*index + 1];
  *index += 2;
  return 1;
}

long gazecast_default_domain(void) {
  long domain_id = 0;
  if (!gazecast_parse_long(getenv("ROS_DOMAIN_ID"), 0, 232, &domain_id)) domain_id = 0;
  return domain_id;
}

/* $GAZECAST_CONFIG_DIR/cyclonedds_loopback.xml, as the Fast DDS side looks up gazecast_qos.xml. */
static void default_config_file(char* path, size_t size) {
  const char* config_dir = getenv("GAZECAST_CONFIG_DIR");
  snprintf(path, size, "%s/cyclonedds_loopback.xml",
           config_dir && *config_dir ? config_dir : GAZECAST_DEFAULT_CONFIG_DIR);
}

dds_entity_t gazecast_create_participant(const char* program, long domain_id, const char* config_file) {
  const char* environment_uri = getenv("CYCLONEDDS_URI");
  if (config_file == NULL && environment_uri != NULL && *environment_uri != '\0') {
    fprintf(stderr, "%s: Cyclone DDS configuration from CYCLONEDDS_URI=%s\n", program, environment_uri);
  } else {
    char default_path[PATH_MAX];
    if (config_file == NULL) {
      default_config_file(default_path, sizeof default_path);
      config_file = default_path;
    }
    FILE* probe = fopen(config_file, "r");
    if (probe == NULL) {
      fprintf(stderr, "%s: cannot read the Cyclone DDS configuration %s: %s\n", program, config_file,
              strerror(errno));
      return DDS_RETCODE_BAD_PARAMETER;
    }
    fclose(probe);
    char uri[PATH_MAX + 16];
    snprintf(uri, sizeof uri, "file://%s", config_file);
    fprintf(stderr, "%s: Cyclone DDS configuration from %s\n", program, uri);
    const dds_entity_t domain = dds_create_domain((dds_domainid_t)domain_id, uri);
    if (domain < 0) {
      fprintf(stderr, "%s: cannot create DDS domain %ld from %s: %s\n", program, domain_id, config_file,
              dds_strretcode(domain));
      return domain;
    }
  }
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain_id, NULL, NULL);
  if (participant < 0)
    fprintf(stderr, "%s: cannot create a participant on domain %ld: %s\n", program, domain_id,
            dds_strretcode(participant));
  return participant;
}

double gazecast_monotonic_seconds(void) {
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (double)now.tv_sec + (double)now.tv_nsec * 1e-9;
}
