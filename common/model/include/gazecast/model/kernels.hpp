// The inference hot spot, an affine map y = x · wᵀ + b (every Linear and, after im2col, every Conv1d),
// compiled for several instruction sets and picked once at run time for the CPU it runs on: AVX-512, AVX2
// with FMA, or the baseline x86-64 (SSE2) the rest of the build targets. A portable binary thus uses the wide
// vector units where they exist, without a build flag for the user to know. The variants are Eigen and the
// compiler's vector types compiled with other flags; each renames Eigen's namespace so that their template
// instantiations never mix.
#pragma once

namespace gazecast::model::kernels {

// y (rows × out) = x (rows × in) · wᵀ + b, with w (out × in) and all matrices row-major and contiguous;
// b may be null (no bias).
void Affine(const float* x, int rows, int in, const float* w, int out, const float* b, float* y);

// The same map from the weights stored transposed, wt (in × out, each row `stride` ≥ out floats apart, a
// multiple of kTransposedAlign, the padding zeros): the kernel for the few rows of a forecast, which streams
// wt without the repacking a general matrix product does on every call.
constexpr int kTransposedAlign = 32;
void AffineTransposed(const float* x, int rows, int in, const float* wt, int stride, int out, const float* b,
                      float* y);

// "avx512f", "avx2+fma" or "baseline": the variant Affine runs. $GAZECAST_KERNELS=baseline|avx2 caps it
// (for comparisons and tests), and with it every other code that follows VectorIsa (the timed reach's fit,
// predict/reach_fit.hpp).
const char* InstructionSet();
enum class VectorIsa { kBaseline, kAvx2Fma, kAvx512 };
VectorIsa ChosenVectorIsa();  // the same choice

// The variants themselves, each only to be called where the CPU has its instructions.
void AffineBaseline(const float* x, int rows, int in, const float* w, int out, const float* b, float* y);
void AffineAvx2(const float* x, int rows, int in, const float* w, int out, const float* b, float* y);
void AffineAvx512(const float* x, int rows, int in, const float* w, int out, const float* b, float* y);
void AffineTransposedBaseline(const float* x, int rows, int in, const float* wt, int stride, int out,
                              const float* b, float* y);
void AffineTransposedAvx2(const float* x, int rows, int in, const float* wt, int stride, int out,
                          const float* b, float* y);
void AffineTransposedAvx512(const float* x, int rows, int in, const float* wt, int stride, int out,
                            const float* b, float* y);

}  // namespace gazecast::model::kernels
