// The kernels for AVX-512 (compiled with -mavx512f -mavx2 -mfma).
#define Eigen GazecastEigenAvx512
#define GAZECAST_EIGEN GazecastEigenAvx512
#define GAZECAST_AFFINE AffineAvx512
#define GAZECAST_AFFINE_TRANSPOSED AffineTransposedAvx512
#define GAZECAST_VECTOR_BYTES 64
#include "gazecast/model/kernels.hpp"
#include "kernels_variant.inc"
