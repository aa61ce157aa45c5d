// The body of one set of kernel variants; included by a file that names them (GAZECAST_AFFINE,
// GAZECAST_AFFINE_TRANSPOSED), sets the vector width (GAZECAST_VECTOR_BYTES) and renamed Eigen's namespace
// (GAZECAST_EIGEN) before including Eigen, compiled with that variant's instruction-set flags.
#include <Eigen/Core>
#include <algorithm>
#include <cstring>

namespace gazecast::model::kernels {

void GAZECAST_AFFINE(const float* x, int rows, int in, const float* w, int out, const float* b, float* y) {
  using RowMajor = GAZECAST_EIGEN::Matrix<float, GAZECAST_EIGEN::Dynamic, GAZECAST_EIGEN::Dynamic,
                                          GAZECAST_EIGEN::RowMajor>;
  const GAZECAST_EIGEN::Map<const RowMajor> xm(x, rows, in), wm(w, out, in);
  GAZECAST_EIGEN::Map<RowMajor> ym(y, rows, out);
  ym.noalias() = xm * wm.transpose();
  if (b)
    ym.rowwise() +=
        GAZECAST_EIGEN::Map<const GAZECAST_EIGEN::Matrix<float, 1, GAZECAST_EIGEN::Dynamic>>(b, out);
}

namespace {

// The compiler's vector of the variant's width; the arithmetic below becomes its instructions.
using Lanes = float __attribute__((vector_size(GAZECAST_VECTOR_BYTES)));
constexpr int kLanes = GAZECAST_VECTOR_BYTES / sizeof(float);
constexpr int kRowBlock = 4;  // input rows per register block
static_assert(kTransposedAlign % kLanes == 0, "a padded row must hold whole vectors");

inline Lanes Load(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void Store(float* p, Lanes v) {
  std::memcpy(p, &v, sizeof v);
}

// Outputs [o, o + valid) of rows [r, r + R), valid ≤ V lanes: R × V vector accumulators, one pass over the
// inputs, each step a broadcast input times V vectors of the transposed weights (the row padding keeps the
// loads inside the matrix; only the valid outputs are stored). R × V ≥ 8 independent sums hide the
// latency of the fused multiply-adds, and each weight vector loaded serves R of them. Every output is its
// bias plus the products in input order, whatever R and V: a row's result does not depend on its block.
template <int R, int V>
void Chunk(const float* x, int in, const float* wt, int stride, const float* b, float* y, int out, int o,
           int valid) {
  constexpr int kWidth = V * kLanes;
  float bias[kWidth] = {};
  if (b) std::memcpy(bias, b + o, sizeof(float) * static_cast<size_t>(valid));
  Lanes acc[R][V];
  for (int r = 0; r < R; ++r)
    for (int v = 0; v < V; ++v) acc[r][v] = Load(bias + v * kLanes);
  const float* w = wt + o;
  for (int i = 0; i < in; ++i, w += stride) {
    Lanes wv[V];
    for (int v = 0; v < V; ++v) wv[v] = Load(w + v * kLanes);
    for (int r = 0; r < R; ++r) {
      const float xi = x[static_cast<size_t>(r) * in + i];
      for (int v = 0; v < V; ++v) acc[r][v] += xi * wv[v];
    }
  }
  for (int r = 0; r < R; ++r) {
    float row[kWidth];
    for (int v = 0; v < V; ++v) Store(row + v * kLanes, acc[r][v]);
    std::memcpy(y + static_cast<size_t>(r) * out + o, row, sizeof(float) * static_cast<size_t>(valid));
  }
}

template <int R>
void RowBlock(const float* x, int in, const float* wt, int stride, int out, const float* b, float* y) {
  // Vectors per chunk: as many as R × kWide accumulators and kWide weight vectors leave registers for (32
  // with AVX-512, 16 below it). Against 8, 4, 2 vectors for R = 1, 2, 4 (2026-12-19, one core): the 44-frame
  // forecast 16 % faster with AVX-512, 8–11 % with AVX2, the 8-frame one within the noise; same outputs.
  constexpr int kWide = kLanes == 16 ? (R <= 2 ? 8 : 6) : (R == 1 ? 8 : R == 2 ? 5 : 3);
  int o = 0;
  for (; o < out && o + kWide * kLanes <= stride; o += kWide * kLanes)
    Chunk<R, kWide>(x, in, wt, stride, b, y, out, o, std::min(kWide * kLanes, out - o));
  // The rest in two-vector chunks, and one vector where two would load past the padded row (after an odd
  // kWide).
  for (; o < out && o + 2 * kLanes <= stride; o += 2 * kLanes)
    Chunk<R, 2>(x, in, wt, stride, b, y, out, o, std::min(2 * kLanes, out - o));
  if (o < out) Chunk<R, 1>(x, in, wt, stride, b, y, out, o, out - o);
}

}  // namespace

void GAZECAST_AFFINE_TRANSPOSED(const float* x, int rows, int in, const float* wt, int stride, int out,
                                const float* b, float* y) {
  for (int r = 0; r < rows; r += kRowBlock) {
    const float* xr = x + static_cast<size_t>(r) * in;
    float* yr = y + static_cast<size_t>(r) * out;
    switch (std::min(kRowBlock, rows - r)) {
      case 4:
        RowBlock<4>(xr, in, wt, stride, out, b, yr);
        break;
      case 3:
        RowBlock<3>(xr, in, wt, stride, out, b, yr);
        break;
      case 2:
        RowBlock<2>(xr, in, wt, stride, out, b, yr);
        break;
      default:
        RowBlock<1>(xr, in, wt, stride, out, b, yr);
    }
  }
}

}  // namespace gazecast::model::kernels
