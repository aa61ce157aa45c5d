#include "gazecast/model/kernels.hpp"

#include <cstdlib>
#include <cstring>

#define GAZECAST_EIGEN Eigen
#define GAZECAST_AFFINE AffineBaseline
#define GAZECAST_AFFINE_TRANSPOSED AffineTransposedBaseline
#define GAZECAST_VECTOR_BYTES 16
#include "kernels_variant.inc"

namespace gazecast::model::kernels {
namespace {

using AffineFn = void (*)(const float*, int, int, const float*, int, const float*, float*);

using AffineTransposedFn = void (*)(const float*, int, int, const float*, int, int, const float*, float*);

struct Choice {
  AffineFn affine;
  AffineTransposedFn affine_transposed;
  VectorIsa isa;
};

Choice Choose() {
  const char* cap = std::getenv("GAZECAST_KERNELS");
  const bool allow_avx512 = !cap || !*cap || std::strcmp(cap, "avx512") == 0;
  const bool allow_avx2 = allow_avx512 || std::strcmp(cap, "avx2") == 0;
  __builtin_cpu_init();
  if (allow_avx512 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma"))
    return {AffineAvx512, AffineTransposedAvx512, VectorIsa::kAvx512};
  if (allow_avx2 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return {AffineAvx2, AffineTransposedAvx2, VectorIsa::kAvx2Fma};
  return {AffineBaseline, AffineTransposedBaseline, VectorIsa::kBaseline};
}

const Choice& Chosen() {
  static const Choice choice = Choose();
  return choice;
}

}  // namespace

void Affine(const float* x, int rows, int in, const float* w, int out, const float* b, float* y) {
  Chosen().affine(x, rows, in, w, out, b, y);
}

void AffineTransposed(const float* x, int rows, int in, const float* wt, int stride, int out, const float* b,
                      float* y) {
  Chosen().affine_transposed(x, rows, in, wt, stride, out, b, y);
}

const char* InstructionSet() {
  switch (Chosen().isa) {
    case VectorIsa::kAvx512:
      return "avx512f";
    case VectorIsa::kAvx2Fma:
      return "avx2+fma";
    case VectorIsa::kBaseline:
      break;
  }
  return "baseline";
}

VectorIsa ChosenVectorIsa() {
  return Chosen().isa;
}

}  // namespace gazecast::model::kernels
