// The fit's AVX2 variant (compiled with -mavx2).
#define GAZECAST_FIT FitReachDistancesAvx2
#define GAZECAST_FIT_BYTES 32
#include "reach_fit_lanes.inc"
