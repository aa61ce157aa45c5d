#include "gazecast/model/resblock.hpp"

#include <algorithm>

namespace gazecast::model {

template <class S>
ResBlock<S>::ResBlock(ParamArena<S>* arena, const std::string& name, int width, int dilation, Rng& rng,
                      bool causal) {
  const ConvShape shape = causal ? ConvShape{width, width, 3, 1, dilation, 2 * dilation, 0}
                                 : ConvShape{width, width, 3, 1, dilation, dilation};
  dilated_ = Conv1d<S>(arena, name + ".conv1", shape, rng);
  pointwise_ = Conv1d<S>(arena, name + ".conv2", {width, width, 1, 1, 1, 0}, rng);
}

template <class S>
Mat<S> ResBlock<S>::Forward(const Mat<S>& x) {
  return x + pointwise_.Forward(relu2_.Forward(dilated_.Forward(relu1_.Forward(x))));
}

template <class S>
Mat<S> ResBlock<S>::Backward(const Mat<S>& dy) {
  return dy + relu1_.Backward(dilated_.Backward(relu2_.Backward(pointwise_.Backward(dy))));
}

template <class S>
Mat<S> ResBlock<S>::Apply(const Mat<S>& x) const {
  Mat<S> y = pointwise_.Apply(relu2_.Apply(dilated_.Apply(relu1_.Apply(x))));
  y += x;  // the residual added into the branch's output: no new matrix, and b + a is a + b to the bit
  return y;
}

template <class S>
int ResBlock<S>::ApplyFrom(const Mat<S>& x, int changed, Mat<S>* y) const {
  const int t = static_cast<int>(x.rows());
  const int first = std::min({dilated_.FirstOutputSeeing(changed), static_cast<int>(y->rows()), t});
  y->conservativeResize(t, x.cols());
  if (first < t) {
    Mat<S> branch = pointwise_.Apply(relu2_.Apply(dilated_.ApplyRows(relu1_.Apply(x), first)));
    branch += x.bottomRows(t - first);  // as Apply adds it, row for row
    y->bottomRows(t - first) = branch;
  }
  return first;
}

template <class S>
std::vector<ResBlock<S>> MakeResStack(ParamArena<S>* arena, const std::string& name, int width, int depth,
                                      int growth, Rng& rng, bool causal) {
  std::vector<ResBlock<S>> blocks;
  for (int i = depth - 1; i >= 0; --i) {
    int dilation = 1;
    for (int k = 0; k < i; ++k) dilation *= growth;
    blocks.emplace_back(arena, name + "." + std::to_string(depth - 1 - i), width, dilation, rng, causal);
  }
  return blocks;
}

template class ResBlock<float>;
template class ResBlock<double>;
template std::vector<ResBlock<float>> MakeResStack(ParamArena<float>*, const std::string&, int, int, int,
                                                   Rng&, bool);
template std::vector<ResBlock<double>> MakeResStack(ParamArena<double>*, const std::string&, int, int, int,
                                                    Rng&, bool);

}  // namespace gazecast::model
