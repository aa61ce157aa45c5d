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
  KeptRows<S> tokens;
  ApplyInto(codes, gaze, &tokens);
  return tokens.Output();
}

template <class S>
void TokenFusion<S>::ApplyInto(const std::vector<int>& codes, const RowsRef<S>& gaze,
                               KeptRows<S>* tokens) const {
  const auto rows = static_cast<Eigen::Index>(codes.size());
  if (fusion_ == Fusion::kLinear) {
    thread_local KeptRows<S> both, g;  // code and gaze rows side by side; read only in this call
    Eigen::Map<Mat<S>> side_by_side = Shaped(&both, rows, 2 * dim_);
    for (Eigen::Index i = 0; i < rows; ++i) side_by_side.row(i).head(dim_) = code_.Row(codes[i]);
    gaze_.ApplyInto(gaze, &g);
    side_by_side.rightCols(dim_) = g.Output();
    mix_.ApplyInto(side_by_side, tokens);
    relu_.ApplyInPlace(tokens->View());
    return;
  }
  const Mat<S> e = code_.Apply(codes);
  Eigen::Map<Mat<S>> out = Shaped(tokens, rows, dim_);
  if (fusion_ == Fusion::kNone) {
    out = e;
    return;
  }
  const Mat<S> g = gaze_.Apply(gaze);
  if (fusion_ == Fusion::kSum) {
    out = e + g;
    return;
  }
  const S* k = static_cast<const ParamArena<S>*>(arena_)->Value(conv_);
  out = (k[0] * e + k[1] * g).array() + k[2];
}

template <class S>
double TokenFusion<S>::Flops(int t) const {
  if (fusion_ == Fusion::kNone) return 0;
  return gaze_.Flops(t) + (fusion_ == Fusion::kLinear ? mix_.Flops(t) : 3.0 * t * dim_);
}

template class TokenFusion<float>;
template class TokenFusion<double>;

}  // namespace gazecast::model
