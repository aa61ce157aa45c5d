// The object condition O': each object's key points → Linear → ReLU, max-pooled over the objects (so the
// result is exactly the same for any order), → Linear → D_x. No objects gives the pooled vector 0.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/layers.hpp"
#include "gazecast/model/linear.hpp"

namespace gazecast::model {

template <class S>
class ObjectEncoder {
 public:
  ObjectEncoder() = default;
  ObjectEncoder(ParamArena<S>* arena, const std::string& name, int in, int dim, Rng& rng);

  Mat<S> Forward(const Mat<S>& objects);  // (objects × in) → (1 × dim)
  Mat<S> Backward(const Mat<S>& dy);      // → gradient per object row
  Mat<S> Apply(const Mat<S>& objects) const;
  void ApplyInto(const Mat<S>& objects, Mat<S>* token) const;  // the intermediates in the thread's buffers

 private:
  void Pool(const RowsRef<S>& h, std::vector<int>* argmax, Mat<S>* pooled) const;

  Linear<S> per_object_, out_;
  Relu<S> relu_;
  std::vector<int> argmax_;
  int count_ = 0, dim_ = 0;
};

}  // namespace gazecast::model
