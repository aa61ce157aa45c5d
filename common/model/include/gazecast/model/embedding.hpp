// A lookup table: index i → row i of a (count × dim) matrix.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/arena.hpp"

namespace gazecast::model {

template <class S>
class Embedding {
 public:
  Embedding() = default;
  Embedding(ParamArena<S>* arena, const std::string& name, int count, int dim, Rng& rng, double sd = 0.02);

  Mat<S> Forward(const std::vector<int>& ids);
  void Backward(const Mat<S>& dy);
  Mat<S> Apply(const std::vector<int>& ids) const;
  ConstRowVecMap<S> Row(int id) const;  // row `id` of the table, in place

  int count() const { return count_; }
  int dim() const { return dim_; }

 private:
  ParamArena<S>* arena_ = nullptr;
  size_t w_ = 0;
  int count_ = 0, dim_ = 0;
  std::vector<int> ids_;
};

}  // namespace gazecast::model
