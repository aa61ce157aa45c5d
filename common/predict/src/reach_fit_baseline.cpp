// The fit's baseline variant (the SSE2 of every x86-64 build).
#define GAZECAST_FIT FitReachDistancesBaseline
#define GAZECAST_FIT_BYTES 16
#include "reach_fit_lanes.inc"
