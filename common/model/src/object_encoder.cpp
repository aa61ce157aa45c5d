#include "gazecast/model/object_encoder.hpp"

namespace gazecast::model {

template <class S>
ObjectEncoder<S>::ObjectEncoder(ParamArena<S>* arena, const std::string& name, int in, int dim, Rng& rng)
    : dim_(dim) {
  per_object_ = Linear<S>(arena, name + ".embed", in, dim, rng);
  out_ = Linear<S>(arena, name + ".out", dim, dim, rng);
}

template <class S>
void ObjectEncoder<S>::Pool(const RowsRef<S>& h, std::vector<int>* argmax, Mat<S>* pooled) const {
  pooled->setZero(1, dim_);
  argmax->assign(dim_, -1);
  for (int c = 0; c < dim_; ++c)
    for (Eigen::Index o = 0; o < h.rows(); ++o)
      if ((*argmax)[c] < 0 || h(o, c) > (*pooled)(0, c))
        (*pooled)(0, c) = h(o, c), (*argmax)[c] = static_cast<int>(o);
}

template <class S>
Mat<S> ObjectEncoder<S>::Forward(const Mat<S>& objects) {
  count_ = static_cast<int>(objects.rows());
  if (count_ == 0) {
    argmax_.assign(dim_, -1);
    return out_.Forward(Mat<S>::Zero(1, dim_));
  }
  Mat<S> pooled;
  Pool(relu_.Forward(per_object_.Forward(objects)), &argmax_, &pooled);
  return out_.Forward(pooled);
}

template <class S>
Mat<S> ObjectEncoder<S>::Backward(const Mat<S>& dy) {
  const Mat<S> dpooled = out_.Backward(dy);
  if (count_ == 0) return Mat<S>(0, per_object_.in());
  Mat<S> dh = Mat<S>::Zero(count_, dim_);
  for (int c = 0; c < dim_; ++c) dh(argmax_[c], c) = dpooled(0, c);
  return per_object_.Backward(relu_.Backward(dh));
}

template <class S>
Mat<S> ObjectEncoder<S>::Apply(const Mat<S>& objects) const {
  Mat<S> token;
  ApplyInto(objects, &token);
  return token;
}

template <class S>
void ObjectEncoder<S>::ApplyInto(const Mat<S>& objects, Mat<S>* token) const {
  thread_local KeptRows<S> hidden;  // read only in this call, as the two below
  thread_local Mat<S> pooled;
  thread_local std::vector<int> argmax;
  if (objects.rows() == 0) {
    pooled.setZero(1, dim_);
  } else {
    per_object_.ApplyInto(objects, &hidden);
    relu_.ApplyInPlace(hidden.View());
    Pool(hidden.Output(), &argmax, &pooled);
  }
  out_.ApplyInto(pooled, token);
}

template class ObjectEncoder<float>;
template class ObjectEncoder<double>;

}  // namespace gazecast::model
