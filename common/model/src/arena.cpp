#include "gazecast/model/arena.hpp"

#include <algorithm>

#include "gazecast/model/kernels.hpp"

namespace gazecast::model {

template <class S>
size_t ParamArena<S>::Add(const std::string& name, const std::vector<int>& shape, bool decay) {
  size_t size = 1;
  for (int d : shape) size *= static_cast<size_t>(d);
  ParamInfo info{name, shape, values_.size(), size, decay};
  values_.resize(values_.size() + size, S(0));
  grads_.resize(values_.size(), S(0));
  params_.push_back(info);
  return info.offset;
}

template <class S>
void ParamArena<S>::FreezeForInference() {
  if (frozen_) return;
  transposed_.clear();
  transposed_entries_.clear();
  for (const ParamInfo& p : params_) {
    if (p.shape.size() < 2) continue;
    const size_t rows = static_cast<size_t>(p.shape[0]), cols = p.size / rows;
    const size_t stride =
        (rows + kernels::kTransposedAlign - 1) / kernels::kTransposedAlign * kernels::kTransposedAlign;
    transposed_entries_.push_back({p.offset, transposed_.size(), static_cast<int>(stride)});
    transposed_.resize(transposed_.size() + cols * stride, S(0));
    S* t = transposed_.data() + transposed_entries_.back().transposed_offset;
    for (size_t r = 0; r < rows; ++r)
      for (size_t c = 0; c < cols; ++c) t[c * stride + r] = values_[p.offset + r * cols + c];
  }
  std::sort(transposed_entries_.begin(), transposed_entries_.end(),
            [](const TransposedEntry& a, const TransposedEntry& b) { return a.offset < b.offset; });
  frozen_ = true;
}

template <class S>
typename ParamArena<S>::TransposedMatrix ParamArena<S>::Transposed(size_t offset) const {
  const auto it = std::lower_bound(transposed_entries_.begin(), transposed_entries_.end(), offset,
                                   [](const TransposedEntry& e, size_t wanted) { return e.offset < wanted; });
  if (it == transposed_entries_.end() || it->offset != offset) return {};
  return {transposed_.data() + it->transposed_offset, it->stride};
}

template <class S>
void ParamArena<S>::ZeroGrad() {
  std::fill(grads_.begin(), grads_.end(), S(0));
}

template <class S>
void ParamArena<S>::FillNormal(size_t offset, size_t size, double sd, Rng& rng) {
  MutableValues();
  for (size_t i = 0; i < size; ++i) values_[offset + i] = static_cast<S>(rng.Normal(0.0, sd));
}

template <class S>
void ParamArena<S>::Fill(size_t offset, size_t size, S value) {
  MutableValues();
  std::fill(values_.begin() + offset, values_.begin() + offset + size, value);
}

template <class S>
const ParamInfo* ParamArena<S>::Find(const std::string& name) const {
  for (const auto& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

void ArenaAffine(const ParamArena<float>& arena, size_t w, const float* x, int rows, int in, int out,
                 const float* b, float* y) {
  if (const auto wt = arena.Transposed(w); wt.values)
    kernels::AffineTransposed(x, rows, in, wt.values, wt.stride, out, b, y);
  else
    kernels::Affine(x, rows, in, arena.Value(w), out, b, y);
}

template class ParamArena<float>;
template class ParamArena<double>;

}  // namespace gazecast::model
