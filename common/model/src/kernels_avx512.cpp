// Affine for AVX-512 (compiled with -mavx512f -mavx2 -mfma).
#define Eigen GazecastEigenAvx512
#define GAZECAST_EIGEN GazecastEigenAvx512
#define GAZECAST_AFFINE AffineAvx512
#include "gazecast/model/kernels.hpp"
#include "kernels_variant.inc"
