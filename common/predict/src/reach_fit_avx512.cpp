// The fit's AVX-512 variant (compiled with -mavx512f).
#define GAZECAST_FIT FitReachDistancesAvx512
#define GAZECAST_FIT_BYTES 64
#include "reach_fit_lanes.inc"
