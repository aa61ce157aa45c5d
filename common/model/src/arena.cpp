#include "gazecast/model/arena.hpp"

#include <algorithm>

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
void ParamArena<S>::ZeroGrad() {
  std::fill(grads_.begin(), grads_.end(), S(0));
}

template <class S>
void ParamArena<S>::FillNormal(size_t offset, size_t size, double sd, Rng& rng) {
  for (size_t i = 0; i < size; ++i) values_[offset + i] = static_cast<S>(rng.Normal(0.0, sd));
}

template <class S>
void ParamArena<S>::Fill(size_t offset, size_t size, S value) {
  std::fill(values_.begin() + offset, values_.begin() + offset + size, value);
}

template <class S>
const ParamInfo* ParamArena<S>::Find(const std::string& name) const {
  for (const auto& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

template class ParamArena<float>;
template class ParamArena<double>;

}  // namespace gazecast::model
