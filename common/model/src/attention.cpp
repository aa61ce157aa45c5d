#include "gazecast/model/attention.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gazecast::model {

template <class S>
CausalSelfAttention<S>::CausalSelfAttention(ParamArena<S>* arena, const std::string& name, int dim, int heads,
                                            Rng& rng, double proj_sd)
    : dim_(dim), heads_(heads) {
  qkv_ = Linear<S>(arena, name + ".qkv", dim, 3 * dim, rng);
  proj_ = Linear<S>(arena, name + ".proj", dim, dim, rng);
  const ParamInfo* w = arena->Find(name + ".proj.weight");
  arena->FillNormal(w->offset, w->size, proj_sd, rng);
}

template <class S>
Mat<S> CausalSelfAttention<S>::Forward(const Mat<S>& x) {
  const int t_len = static_cast<int>(x.rows());
  const int hd = dim_ / heads_;
  const S scale = S(1) / std::sqrt(static_cast<S>(hd));
  qkv_out_ = qkv_.Forward(x);
  att_.assign(heads_, Mat<S>());
  y_.resize(t_len, dim_);
  for (int h = 0; h < heads_; ++h) {
    const auto q = qkv_out_.middleCols(h * hd, hd);
    const auto k = qkv_out_.middleCols(dim_ + h * hd, hd);
    const auto v = qkv_out_.middleCols(2 * dim_ + h * hd, hd);
    Mat<S> a = (q * k.transpose()) * scale;
    for (int i = 0; i < t_len; ++i) {
      const S top = a.row(i).head(i + 1).maxCoeff();
      a.row(i).head(i + 1) = (a.row(i).head(i + 1).array() - top).exp();
      a.row(i).head(i + 1) /= a.row(i).head(i + 1).sum();
      a.row(i).tail(t_len - i - 1).setZero();
    }
    y_.middleCols(h * hd, hd) = a * v;
    att_[h] = std::move(a);
  }
  return proj_.Forward(y_);
}

template <class S>
Mat<S> CausalSelfAttention<S>::Backward(const Mat<S>& dy) {
  const int hd = dim_ / heads_;
  const S scale = S(1) / std::sqrt(static_cast<S>(hd));
  const Mat<S> dheads = proj_.Backward(dy);
  Mat<S> dqkv(qkv_out_.rows(), qkv_out_.cols());
  for (int h = 0; h < heads_; ++h) {
    const auto q = qkv_out_.middleCols(h * hd, hd);
    const auto k = qkv_out_.middleCols(dim_ + h * hd, hd);
    const auto v = qkv_out_.middleCols(2 * dim_ + h * hd, hd);
    const Mat<S>& a = att_[h];
    const auto dyh = dheads.middleCols(h * hd, hd);
    dqkv.middleCols(2 * dim_ + h * hd, hd) = a.transpose() * dyh;
    const Mat<S> da = dyh * v.transpose();
    Mat<S> ds = a.cwiseProduct(da);
    const Vec<S> row_dot = ds.rowwise().sum();
    ds -= a.cwiseProduct(row_dot.replicate(1, a.cols()));
    ds *= scale;  // masked entries have a = 0, so their ds is 0 too
    dqkv.middleCols(h * hd, hd) = ds * k;
    dqkv.middleCols(dim_ + h * hd, hd) = ds.transpose() * q;
  }
  return qkv_.Backward(dqkv);
}

template <class S>
void CausalSelfAttention<S>::Attend(const RowsRef<S>& qkv, int row, const KvCache<S>& cache, int seen,
                                    RowVec<S>* weights, Eigen::Map<Mat<S>> y) const {
  const int hd = dim_ / heads_;
  const S scale = S(1) / std::sqrt(static_cast<S>(hd));
  auto w = weights->head(seen);
  for (int h = 0; h < heads_; ++h) {
    const auto k = cache.k.block(0, h * hd, seen, hd);
    const auto v = cache.v.block(0, h * hd, seen, hd);
    w.noalias() = qkv.block(row, h * hd, 1, hd).lazyProduct(k.transpose()) * scale;
    w = (w.array() - w.maxCoeff()).exp();
    w /= w.sum();
    y.block(row, h * hd, 1, hd).noalias() = w.lazyProduct(v);
  }
}

template <class S>
Mat<S> CausalSelfAttention<S>::Step(const Mat<S>& x, KvCache<S>* cache) const {
  AttentionBuffers<S> buffers;
  KeptRows<S> out;
  StepInto(x, cache, &buffers, &out);
  return out.Output();
}

template <class S>
void CausalSelfAttention<S>::StepInto(const RowsRef<S>& x, KvCache<S>* cache, AttentionBuffers<S>* b,
                                      KeptRows<S>* out) const {
  const int rows = static_cast<int>(x.rows()), start = cache->length, n = start + rows;
  qkv_.ApplyInto(x, &b->qkv);
  const auto qkv = b->qkv.Output();
  cache->k.middleRows(start, rows) = qkv.middleCols(dim_, dim_);
  cache->v.middleRows(start, rows) = qkv.middleCols(2 * dim_, dim_);
  cache->length = n;
  Eigen::Map<Mat<S>> heads = Shaped(&b->heads, rows, dim_);
  if (b->weights.size() < n) b->weights.resize(std::max<Eigen::Index>(n, cache->k.rows()));
  // Row i sees the cache and itself, not the rows after it, and is computed with the same products as a
  // Step of that row alone: extending by several rows gives what stepping through them does, to the bit.
  for (int i = 0; i < rows; ++i) Attend(qkv, i, *cache, start + i + 1, &b->weights, heads);
  proj_.ApplyInto(b->heads.Output(), out);
}

template <class S>
void CausalSelfAttention<S>::StepEachInto(const RowsRef<S>& x, const std::vector<KvCache<S>*>& caches,
                                          AttentionBuffers<S>* b, KeptRows<S>* out) const {
  const int rows = static_cast<int>(x.rows());
  if (rows != static_cast<int>(caches.size()))
    throw std::invalid_argument("attention: " + std::to_string(rows) + " rows for " +
                                std::to_string(caches.size()) + " caches");
  qkv_.ApplyInto(x, &b->qkv);
  const auto qkv = b->qkv.Output();
  Eigen::Map<Mat<S>> heads = Shaped(&b->heads, rows, dim_);
  for (int i = 0; i < rows; ++i) {
    KvCache<S>& cache = *caches[static_cast<size_t>(i)];
    if (cache.length >= cache.k.rows()) throw std::out_of_range("attention: a key/value cache is full");
    cache.k.row(cache.length) = qkv.block(i, dim_, 1, dim_);
    cache.v.row(cache.length) = qkv.block(i, 2 * dim_, 1, dim_);
    ++cache.length;
    if (b->weights.size() < cache.length)
      b->weights.resize(std::max<Eigen::Index>(cache.length, cache.k.rows()));
    Attend(qkv, i, cache, cache.length, &b->weights, heads);
  }
  proj_.ApplyInto(b->heads.Output(), out);
}

template <class S>
double CausalSelfAttention<S>::Flops(int t) const {
  return qkv_.Flops(t) + proj_.Flops(t) + 2.0 * 2.0 * t * (t + 1) / 2.0 * dim_;
}

template class CausalSelfAttention<float>;
template class CausalSelfAttention<double>;

}  // namespace gazecast::model
