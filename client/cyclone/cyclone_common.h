/* Shared by the Cyclone DDS interop programs: command-line numbers, the loopback-only domain, the clock. */
#ifndef GAZECAST_CYCLONE_COMMON_H
#define GAZECAST_CYCLONE_COMMON_H

#include <dds/dds.h>
#include <signal.h>
#include <stdbool.h>

/* Set by SIGINT/SIGTERM; the programs poll it between waits. */
extern volatile sig_atomic_t gazecast_stop_requested;
void gazecast_install_stop_handlers(void);

/* Parses a whole decimal number (or real, for the double variant) in [min, max]; false on anything else. */
bool gazecast_parse_long(const char* text, long min, long max, long* value);
bool gazecast_parse_double(const char* text, double min, double max, double* value);

/* Steps through `--flag value` pairs: on return 1, *flag and *value are the next pair (one of `known`, of
 * `known_count`); 0 at the end; -1 after printing why (unknown flag, missing value). --help prints `usage`
 * and exits 0. Start with *index = 1. */
int gazecast_next_flag(int argc, char** argv, int* index, const char* program, const char* usage,
                       const char* const* known, int known_count, const char** flag, const char** value);

/* The default domain id: $ROS_DOMAIN_ID if set and valid (as a ROS 2 node would pick it), else 0. */
long gazecast_default_domain(void);

/* Creates the participant of `domain_id`. When CYCLONEDDS_URI is unset, or `config_file` is given, the
 * domain is first created from that file (default: the repo's config/cyclonedds_loopback.xml), so these
 * programs never fall back to Cyclone's default of the first multicast-capable interface. Prints the
 * configuration used to stderr under `program`. Returns a negative dds_return_t on failure. */
dds_entity_t gazecast_create_participant(const char* program, long domain_id, const char* config_file);

/* Seconds on the monotonic clock. */
double gazecast_monotonic_seconds(void);

#endif /* GAZECAST_CYCLONE_COMMON_H */
