#include "gazecast/model/embedding.hpp"

#include <stdexcept>

namespace gazecast::model {

template <class S>
Embedding<S>::Embedding(ParamArena<S>* arena, const std::string& name, int count, int dim, Rng& rng,
                        double sd)
    : arena_(arena), count_(count), dim_(dim) {
  w_ = arena->Add(name + ".weight", {count, dim}, false);
  arena->FillNormal(w_, static_cast<size_t>(count) * dim, sd, rng);
}

template <class S>
Mat<S> Embedding<S>::Apply(const std::vector<int>& ids) const {
  Mat<S> y(static_cast<Eigen::Index>(ids.size()), dim_);
  for (size_t i = 0; i < ids.size(); ++i) y.row(static_cast<Eigen::Index>(i)) = Row(ids[i]);
  return y;
}

template <class S>
ConstRowVecMap<S> Embedding<S>::Row(int id) const {
  if (id < 0 || id >= count_) throw std::out_of_range("embedding index out of range");
  const ParamArena<S>* a = arena_;
  return a->ValueRow(w_ + static_cast<size_t>(id) * static_cast<size_t>(dim_), dim_);
}

template <class S>
Mat<S> Embedding<S>::Forward(const std::vector<int>& ids) {
  ids_ = ids;
  return Apply(ids);
}

template <class S>
void Embedding<S>::Backward(const Mat<S>& dy) {
  auto table = arena_->GradMat(w_, count_, dim_);
  for (size_t i = 0; i < ids_.size(); ++i) table.row(ids_[i]) += dy.row(static_cast<Eigen::Index>(i));
}

template class Embedding<float>;
template class Embedding<double>;

}  // namespace gazecast::model
