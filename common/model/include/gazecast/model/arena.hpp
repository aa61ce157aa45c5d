// A flat parameter arena (the llm.c layout): every weight of a model lives in one contiguous value array
// with a gradient array beside it, so that the optimiser, gradient clipping and the model file walk one
// buffer. Layers keep offsets into it, never pointers, so the arena may grow while a model is built.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "gazecast/core/rng.hpp"

namespace gazecast::model {

// Sequences are (time × channels), row-major: one row per step, as the layers consume them.
template <class S>
using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <class S>
using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using RowVec = Eigen::Matrix<S, 1, Eigen::Dynamic>;
template <class S>
using MatMap = Eigen::Map<Mat<S>>;
template <class S>
using RowVecMap = Eigen::Map<RowVec<S>>;
template <class S>
using ConstMatMap = Eigen::Map<const Mat<S>>;
template <class S>
using ConstRowVecMap = Eigen::Map<const RowVec<S>>;
// Rows an inference call reads: a Mat, a Map or a block of whole rows of either, bound without a copy.
template <class S>
using RowsRef = Eigen::Ref<const Mat<S>>;

// The first value of rows that lie one after another in memory, as the kernels read them.
template <class S>
const S* ContiguousData(const RowsRef<S>& rows) {
  if (rows.rows() > 1 && rows.outerStride() != rows.cols())
    throw std::invalid_argument("rows of " + std::to_string(rows.cols()) + " values, " +
                                std::to_string(rows.outerStride()) + " apart: not contiguous");
  return rows.data();
}

struct ParamInfo {
  std::string name;
  std::vector<int> shape;
  size_t offset = 0;
  size_t size = 0;
  bool decay = true;  // AdamW weight decay applies (matrices), not to biases, norms and embeddings' scales
};

template <class S>
class ParamArena {
 public:
  // Adds a zero-initialised tensor and returns its offset.
  size_t Add(const std::string& name, const std::vector<int>& shape, bool decay);

  S* Value(size_t offset) { return MutableValues() + offset; }
  const S* Value(size_t offset) const { return values_.data() + offset; }
  S* Grad(size_t offset) { return grads_.data() + offset; }
  MatMap<S> ValueMat(size_t offset, int rows, int cols) { return MatMap<S>(Value(offset), rows, cols); }
  ConstMatMap<S> ValueMat(size_t offset, int rows, int cols) const {
    return ConstMatMap<S>(Value(offset), rows, cols);
  }
  MatMap<S> GradMat(size_t offset, int rows, int cols) { return MatMap<S>(Grad(offset), rows, cols); }
  RowVecMap<S> ValueRow(size_t offset, int n) { return RowVecMap<S>(Value(offset), n); }
  ConstRowVecMap<S> ValueRow(size_t offset, int n) const { return ConstRowVecMap<S>(Value(offset), n); }
  RowVecMap<S> GradRow(size_t offset, int n) { return RowVecMap<S>(Grad(offset), n); }

  // For inference: keeps every matrix parameter (shape out × ...) also transposed, (...) × out with its
  // rows padded by zeros to a multiple of kernels::kTransposedAlign, which the small-batch affine kernel
  // streams without repacking; from then on the values are read-only (changing one throws
  // std::logic_error, as the copies would go stale).
  void FreezeForInference();
  bool Frozen() const { return frozen_; }
  struct TransposedMatrix {
    const S* values = nullptr;  // null: not frozen, or not a matrix
    int stride = 0;             // floats from one row of the transposed matrix to the next
  };
  // The transposed copy of the matrix at `offset`.
  TransposedMatrix Transposed(size_t offset) const;

  void ZeroGrad();
  void FillNormal(size_t offset, size_t size, double sd, Rng& rng);
  void Fill(size_t offset, size_t size, S value);

  std::vector<S>& values() { return MutableValues(), values_; }
  const std::vector<S>& values() const { return values_; }
  std::vector<S>& grads() { return grads_; }
  const std::vector<ParamInfo>& params() const { return params_; }
  const ParamInfo* Find(const std::string& name) const;
  size_t size() const { return values_.size(); }

 private:
  S* MutableValues() {
    if (Frozen()) throw std::logic_error("model parameters are frozen for inference");
    return values_.data();
  }

  struct TransposedEntry {
    size_t offset, transposed_offset;
    int stride;
  };

  std::vector<S> values_;
  bool frozen_ = false;
  std::vector<S> transposed_;
  std::vector<TransposedEntry> transposed_entries_;  // by offset
  std::vector<S> grads_;
  std::vector<ParamInfo> params_;
};

// y (rows × out) = x · wᵀ + b for the matrix parameter at `w` (out × in), b possibly null: the small-batch
// kernel on its transposed copy once the arena is frozen, the general one before (kernels.hpp).
void ArenaAffine(const ParamArena<float>& arena, size_t w, const float* x, int rows, int in, int out,
                 const float* b, float* y);

}  // namespace gazecast::model
