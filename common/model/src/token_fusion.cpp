#include "gazecast/model/token_fusion.hpp"

namespace gazecast::model {

template <class S>
TokenFusion<S>::TokenFusion(ParamArena<S>* arena, Fusion fusion, int codes, int dim, Rng& rng)
    : arena_(arena), fusion_(fusion), dim_(dim) {
  code_ = Embedding<S>(arena, "fusion.code", codes, dim, rng, 1.0);
  if (fusion == Fusion::kNone) return;
  gaze_ = Linear<S>(arena, "fusion.gaze", kGazeFeatureDims, dim, rng);
  if (fusion == Fusion::kLinear) mix_ = Linear<S>(arena, "fusion.mix", 2 * dim, dim, rng);
  if (fusion == Fusion::kConv) {
    conv_ = arena->Add("fusion.conv", {3}, false);
    arena->Value(conv_)[0] = arena->Value(conv_)[1] = S(1);
  }
}

template <class S>
Mat<S> TokenFusion<S>::Forward(const std::vector<int>& codes, const Mat<S>& gaze) {
  e_ = code_.Forward(codes);
  if (fusion_ == Fusion::kNone) return e_;
  g_ = gaze_.Forward(gaze);
  if (fusion_ == Fusion::kSum) return e_ + g_;
  if (fusion_ == Fusion::kConv) {
    const S* k = arena_->Value(conv_);
    return (k[0] * e_ + k[1] * g_).array() + k[2];
  }
  Mat<S> both(e_.rows(), 2 * dim_);
  both << e_, g_;
  return relu_.Forward(mix_.Forward(both));
}

template <class S>
Mat<S> TokenFusion<S>::Backward(const Mat<S>& dy) {
  if (fusion_ == Fusion::kNone) {
    code_.Backward(dy);
    return Mat<S>::Zero(dy.rows(), kGazeFeatureDims);
  }
  Mat<S> de, dg;
  if (fusion_ == Fusion::kSum) {
    de = dg = dy;
  } else if (fusion_ == Fusion::kConv) {
    const S* k = arena_->Value(conv_);
    S* dk = arena_->Grad(conv_);
    dk[0] += dy.cwiseProduct(e_).sum();
    dk[1] += dy.cwiseProduct(g_).sum();
    dk[2] += dy.sum();
    de = k[0] * dy;
    dg = k[1] * dy;
  } else {
    const Mat<S> dboth = mix_.Backward(relu_.Backward(dy));
    de = dboth.leftCols(dim_);
    dg = dboth.rightCols(dim_);
  }
  code_.Backward(de);
  return gaze_.Backward(dg);
}

template <class S>
Mat<S> TokenFusion<S>::Apply(const std::vector<int>& codes, const Mat<S>& gaze) const {
  Mat<S> tokens;
  ApplyInto(codes, gaze, &tokens);
  return tokens;
}

template <class S>
void TokenFusion<S>::ApplyInto(const std::vector<int>& codes, const RowsRef<S>& gaze, Mat<S>* tokens) const {
  if (fusion_ == Fusion::kLinear) {
    // Code and gaze rows side by side in matrices of the thread's, reallocated only when the row count
    // changes; one pair for single rows (a decoding's steps), one for several (its start).
    thread_local Mat<S> both_one, g_one, both_many, g_many;
    const bool one = codes.size() == 1;
    Mat<S>& both = one ? both_one : both_many;
    Mat<S>& g = one ? g_one : g_many;
    both.resize(static_cast<Eigen::Index>(codes.size()), 2 * dim_);
    for (size_t i = 0; i < codes.size(); ++i)
      both.row(static_cast<Eigen::Index>(i)).head(dim_) = code_.Row(codes[i]);
    gaze_.ApplyInto(gaze, &g);
    both.rightCols(dim_) = g;
    mix_.ApplyInto(both, tokens);
    relu_.ApplyInPlace(tokens->data(), static_cast<int>(tokens->rows()), static_cast<int>(tokens->cols()));
    return;
  }
  const Mat<S> e = code_.Apply(codes);
  if (fusion_ == Fusion::kNone) {
    *tokens = e;
    return;
  }
  const Mat<S> g = gaze_.Apply(gaze);
  if (fusion_ == Fusion::kSum) {
    *tokens = e + g;
    return;
  }
  const S* k = static_cast<const ParamArena<S>*>(arena_)->Value(conv_);
  *tokens = (k[0] * e + k[1] * g).array() + k[2];
}

template <class S>
double TokenFusion<S>::Flops(int t) const {
  if (fusion_ == Fusion::kNone) return 0;
  return gaze_.Flops(t) + (fusion_ == Fusion::kLinear ? mix_.Flops(t) : 3.0 * t * dim_);
}

template class TokenFusion<float>;
template class TokenFusion<double>;

}  // namespace gazecast::model
