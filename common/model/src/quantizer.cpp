#include "gazecast/model/quantizer.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
Quantizer<S>::Quantizer(ParamArena<S>* arena, const std::string& name, const VqConfig& c, Rng& rng)
    : arena_(arena), k_(c.codes), d_(c.code_dim), config_(c) {
  w_ = arena->Add(name + ".codebook", {c.codes, c.code_dim}, false);
  arena->FillNormal(w_, static_cast<size_t>(k_) * d_, 1.0, rng);
  ema_count_ = Vec<double>::Ones(k_);
  ema_sum_ = arena->ValueMat(w_, k_, d_).template cast<double>();
}

template <class S>
std::vector<int> Quantizer<S>::Nearest(const Eigen::Ref<const Mat<S>>& e) const {
  std::vector<int> codes;
  NearestInto(e, &codes);
  return codes;
}

template <class S>
void Quantizer<S>::NearestInto(const Eigen::Ref<const Mat<S>>& e, std::vector<int>* codes) const {
  const auto book = static_cast<const ParamArena<S>*>(arena_)->ValueMat(w_, k_, d_);
  thread_local Vec<S> book_sq;  // read only in this call; reallocated only for another codebook
  thread_local std::vector<S> products;
  book_sq = book.rowwise().squaredNorm();
  Eigen::Map<Mat<S>> cross(Grown(products, static_cast<size_t>(e.rows()) * k_), e.rows(), k_);
  cross.noalias() = e * book.transpose();
  codes->resize(static_cast<size_t>(e.rows()));
  for (Eigen::Index t = 0; t < e.rows(); ++t) {
    Eigen::Index best;
    (book_sq.transpose() - S(2) * cross.row(t)).minCoeff(&best);
    (*codes)[static_cast<size_t>(t)] = static_cast<int>(best);
  }
}

template <class S>
Mat<S> Quantizer<S>::Lookup(const std::vector<int>& codes) const {
  Mat<S> q(static_cast<Eigen::Index>(codes.size()), d_);
  LookupInto(codes, q.data());
  return q;
}

template <class S>
void Quantizer<S>::LookupInto(const std::vector<int>& codes, S* q) const {
  const auto book = static_cast<const ParamArena<S>*>(arena_)->ValueMat(w_, k_, d_);
  Eigen::Map<Mat<S>> rows(q, static_cast<Eigen::Index>(codes.size()), d_);
  for (size_t t = 0; t < codes.size(); ++t) rows.row(static_cast<Eigen::Index>(t)) = book.row(codes[t]);
}

template <class S>
QuantizeResult<S> Quantizer<S>::Forward(const Mat<S>& e) {
  e_ = e;
  if (!frozen_) {
    codes_ = Nearest(e);
    sg_e_ = e;
    sg_q_ = Lookup(codes_);
  }
  const Mat<S> q = Lookup(codes_);
  const S n = static_cast<S>(e.rows());
  QuantizeResult<S> r;
  r.codes = codes_;
  r.quantized = e + (sg_q_ - sg_e_);
  if (!config_.ema) r.embedding_loss = (sg_e_ - q).squaredNorm() / n;
  r.commitment_loss = S(config_.commitment) * (e - sg_q_).squaredNorm() / n;
  return r;
}

template <class S>
Mat<S> Quantizer<S>::Backward(const Mat<S>& dquantized, S scale) {
  const S n = static_cast<S>(e_.rows());
  if (!config_.ema) {
    auto dbook = arena_->GradMat(w_, k_, d_);
    const Mat<S> q = Lookup(codes_);
    for (size_t t = 0; t < codes_.size(); ++t) {
      const auto row = static_cast<Eigen::Index>(t);
      dbook.row(codes_[t]) += scale * S(2) / n * (q.row(row) - sg_e_.row(row));
    }
  }
  return dquantized + scale * S(2 * config_.commitment) / n * (e_ - sg_q_);
}

template <class S>
void Quantizer<S>::InitFrom(const Mat<S>& encoded, Rng& rng) {
  auto book = arena_->ValueMat(w_, k_, d_);
  for (int k = 0; k < k_; ++k) book.row(k) = encoded.row(rng.Int(0, static_cast<int>(encoded.rows()) - 1));
  ema_count_ = Vec<double>::Ones(k_);
  ema_sum_ = book.template cast<double>();
}

template <class S>
void Quantizer<S>::EmaUpdate(const Mat<S>& encoded, const std::vector<int>& codes, Rng& rng) {
  const double decay = config_.ema_decay;
  Vec<double> count = Vec<double>::Zero(k_);
  Mat<double> sum = Mat<double>::Zero(k_, d_);
  for (size_t t = 0; t < codes.size(); ++t) {
    count(codes[t]) += 1;
    sum.row(codes[t]) += encoded.row(static_cast<Eigen::Index>(t)).template cast<double>();
  }
  ema_count_ = decay * ema_count_ + (1 - decay) * count;
  ema_sum_ = decay * ema_sum_ + (1 - decay) * sum;
  auto book = arena_->ValueMat(w_, k_, d_);
  for (int k = 0; k < k_; ++k) {
    if (ema_count_(k) >= 1.0) {
      book.row(k) = (ema_sum_.row(k) / ema_count_(k)).template cast<S>();
    } else {  // dead: restart at a random encoder output of this batch
      const auto pick = encoded.row(rng.Int(0, static_cast<int>(encoded.rows()) - 1));
      book.row(k) = pick;
      ema_sum_.row(k) = pick.template cast<double>();
      ema_count_(k) = 1.0;
    }
  }
}

CodeUsage MeasureCodeUsage(const std::vector<int>& counts) {
  double total = 0;
  CodeUsage usage;
  for (int c : counts) total += c, usage.dead += c == 0;
  double entropy = 0;
  for (int c : counts)
    if (c > 0) entropy -= c / total * std::log(c / total);
  usage.perplexity = total > 0 ? std::exp(entropy) : 0.0;
  return usage;
}

template class Quantizer<float>;
template class Quantizer<double>;

}  // namespace gazecast::model
