// Central-difference gradient checks in double precision (the approach of llm.c's test_gpt2.c and
// MiniDNN's check_gradient): the analytic gradient of a scalar loss is compared with
// (L(θ + ε) − L(θ − ε)) / 2ε entry by entry, for parameters and inputs.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "gazecast/model/arena.hpp"

namespace gazecast::model::testing {

using MatD = Mat<double>;

inline MatD RandomMat(int rows, int cols, Rng& rng, double sd = 1.0) {
  MatD m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = rng.Normal(0.0, sd);
  return m;
}

constexpr double kEps = 1e-6;

inline void ExpectClose(double analytic, double numeric, const std::string& what) {
  const double tolerance = 1e-6 + 1e-4 * std::max(std::abs(analytic), std::abs(numeric));
  EXPECT_NEAR(analytic, numeric, tolerance) << what;
}

// Checks up to `per_tensor` entries of every parameter tensor (all of them when per_tensor <= 0).
inline void CheckParams(ParamArena<double>* arena, const std::function<double()>& loss, Rng& rng,
                        int per_tensor = 0) {
  const std::vector<double> analytic = arena->grads();
  for (const auto& p : arena->params()) {
    const int n = static_cast<int>(p.size);
    const int checks = per_tensor > 0 ? std::min(n, per_tensor) : n;
    for (int c = 0; c < checks; ++c) {
      const size_t i = p.offset + (checks == n ? c : rng.Int(0, n - 1));
      double& v = arena->values()[i];
      const double saved = v;
      v = saved + kEps;
      const double plus = loss();
      v = saved - kEps;
      const double minus = loss();
      v = saved;
      ExpectClose(analytic[i], (plus - minus) / (2 * kEps),
                  p.name + "[" + std::to_string(i - p.offset) + "]");
    }
  }
}

// Checks the gradient w.r.t. an input matrix that `loss` reads through *x.
inline void CheckInput(MatD* x, const MatD& analytic, const std::function<double()>& loss,
                       const std::string& name) {
  ASSERT_EQ(x->rows(), analytic.rows()) << name;
  ASSERT_EQ(x->cols(), analytic.cols()) << name;
  for (int i = 0; i < x->rows(); ++i)
    for (int j = 0; j < x->cols(); ++j) {
      const double saved = (*x)(i, j);
      (*x)(i, j) = saved + kEps;
      const double plus = loss();
      (*x)(i, j) = saved - kEps;
      const double minus = loss();
      (*x)(i, j) = saved;
      ExpectClose(analytic(i, j), (plus - minus) / (2 * kEps),
                  name + "(" + std::to_string(i) + "," + std::to_string(j) + ")");
    }
}

}  // namespace gazecast::model::testing
