// The body of one Affine variant; included by a file that names it (GAZECAST_AFFINE) and renamed Eigen's
// namespace (GAZECAST_EIGEN) before including Eigen, compiled with that variant's instruction-set flags.
#include <Eigen/Core>

namespace gazecast::model::kernels {

void GAZECAST_AFFINE(const float* x, int rows, int in, const float* w, int out, const float* b, float* y) {
  using RowMajor = GAZECAST_EIGEN::Matrix<float, GAZECAST_EIGEN::Dynamic, GAZECAST_EIGEN::Dynamic, GAZECAST_EIGEN::RowMajor>;
  const GAZECAST_EIGEN::Map<const RowMajor> xm(x, rows, in), wm(w, out, in);
  GAZECAST_EIGEN::Map<RowMajor> ym(y, rows, out);
  ym.noalias() = xm * wm.transpose();
  if (b) ym.rowwise() += GAZECAST_EIGEN::Map<const GAZECAST_EIGEN::Matrix<float, 1, GAZECAST_EIGEN::Dynamic>>(b, out);
}

}  // namespace gazecast::model::kernels
