// The kernels for AVX2 + FMA (compiled with -mavx2 -mfma).
#define Eigen GazecastEigenAvx2
#define GAZECAST_EIGEN GazecastEigenAvx2
#define GAZECAST_AFFINE AffineAvx2
#define GAZECAST_AFFINE_TRANSPOSED AffineTransposedAvx2
#define GAZECAST_VECTOR_BYTES 32
#include "gazecast/model/kernels.hpp"
#include "kernels_variant.inc"
