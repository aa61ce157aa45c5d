#include "gazecast/model/generator.hpp"

#include <numeric>
#include <stdexcept>
#include <string>

namespace gazecast::model {

template <class S>
Generator<S>::Generator(const GeneratorConfig& c, int codes, uint64_t seed) : config_(c), codes_(codes) {
  if (c.dim % c.heads != 0) throw std::invalid_argument("generator dim must be a multiple of heads");
  Rng rng(seed);
  objects_ = ObjectEncoder<S>(&arena_, "objects", kObjectFeatureDims, c.dim, rng);
  fusion_ = TokenFusion<S>(&arena_, c.fusion, codes, c.dim, rng);
  position_ = Embedding<S>(&arena_, "position", c.max_tokens, c.dim, rng, 0.02);
  for (int l = 0; l < c.layers; ++l)
    blocks_.emplace_back(&arena_, "block" + std::to_string(l), c.dim, c.heads, c.layers, rng);
  final_norm_ = LayerNorm<S>(&arena_, "final_norm", c.dim);
  head_ = Linear<S>(&arena_, "head", c.dim, codes + 1, rng);
}

template <class S>
Mat<S> Generator<S>::Forward(const GeneratorInput<S>& in) {
  length_ = static_cast<int>(in.codes.size()) + 1;
  if (length_ > config_.max_tokens) throw std::invalid_argument("sequence longer than the position table");
  Mat<S> x(length_, config_.dim);
  x.row(0) = objects_.Forward(in.objects);
  if (length_ > 1) x.bottomRows(length_ - 1) = fusion_.Forward(in.codes, in.gaze);
  std::vector<int> positions(length_);
  std::iota(positions.begin(), positions.end(), 0);
  x += position_.Forward(positions);
  for (auto& block : blocks_) x = block.Forward(x);
  return head_.Forward(final_norm_.Forward(x));
}

template <class S>
GeneratorGradients<S> Generator<S>::Backward(const Mat<S>& dlogits) {
  Mat<S> dx = final_norm_.Backward(head_.Backward(dlogits));
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) dx = it->Backward(dx);
  position_.Backward(dx);
  GeneratorGradients<S> g;
  g.objects = objects_.Backward(dx.topRows(1));
  g.gaze = length_ > 1 ? fusion_.Backward(dx.bottomRows(length_ - 1)) : Mat<S>(0, kGazeFeatureDims);
  return g;
}

template <class S>
const Mat<S>& Generator<S>::Head(const RowsRef<S>& tokens, DecodeState<S>* state) const {
  const int rows = static_cast<int>(tokens.rows());
  if (state->position + rows > config_.max_tokens)
    throw std::out_of_range("decoding past the position table");
  // Several tokens at once (a decoding's start, an extension by several codes) go through buffers of the
  // thread's, so that the state's stay the size of one step's.
  thread_local KeptRows<S> many_stream;
  thread_local BlockBuffers<S> many_block;
  Eigen::Map<Mat<S>> x =
      rows == 1 ? Shaped(&state->stream, 1, config_.dim) : Shaped(&many_stream, rows, config_.dim);
  BlockBuffers<S>& block = rows == 1 ? state->block : many_block;
  x = tokens;
  for (int r = 0; r < rows; ++r) x.row(r) += position_.Row(state->position + r);
  for (size_t l = 0; l < blocks_.size(); ++l) blocks_[l].StepInPlace(x, &state->caches[l], &block);
  state->position += rows;
  state->last = x.bottomRows(1);
  final_norm_.ApplyInto(state->last, &state->normed);
  head_.ApplyInto(state->normed, &state->logits);
  return state->logits;
}

template <class S>
DecodeState<S> Generator<S>::Begin(const Mat<S>& objects, Mat<S>* logits) const {
  return Begin(objects, {}, Mat<S>(0, kGazeFeatureDims), logits);
}

template <class S>
DecodeState<S> Generator<S>::Begin(const Mat<S>& objects, const std::vector<int>& codes,
                                   const RowsRef<S>& gaze_rows, Mat<S>* logits) const {
  DecodeState<S> state;
  BeginInto(objects, codes, gaze_rows, &state, logits);
  return state;
}

template <class S>
void Generator<S>::BeginInto(const Mat<S>& objects, const std::vector<int>& codes,
                             const RowsRef<S>& gaze_rows, DecodeState<S>* state, Mat<S>* logits) const {
  state->caches.resize(blocks_.size());
  for (auto& cache : state->caches) cache.Reset(config_.max_tokens, config_.dim);
  state->position = 0;
  thread_local KeptRows<S> tokens, code_tokens;  // read only in this call, as the object's
  thread_local Mat<S> object_token;
  const Eigen::Index observed = static_cast<Eigen::Index>(codes.size());
  Eigen::Map<Mat<S>> all = Shaped(&tokens, 1 + observed, config_.dim);
  objects_.ApplyInto(objects, &object_token);
  all.row(0) = object_token;
  if (observed > 0) {
    fusion_.ApplyInto(codes, gaze_rows, &code_tokens);
    all.bottomRows(observed) = code_tokens.Output();
  }
  *logits = Head(all, state);
}

template <class S>
const Mat<S>& Generator<S>::Step(int code, const RowsRef<S>& gaze_row, DecodeState<S>* state) const {
  thread_local std::vector<int> one(1);  // read only in this call
  one[0] = code;
  return Extend(one, gaze_row, state);
}

template <class S>
const Mat<S>& Generator<S>::Extend(const std::vector<int>& codes, const RowsRef<S>& gaze_rows,
                                   DecodeState<S>* state) const {
  thread_local KeptRows<S> tokens;  // read only in this call; Head copies them into its stream
  fusion_.ApplyInto(codes, gaze_rows, &tokens);
  return Head(tokens.Output(), state);
}

template <class S>
ConstMatMap<S> Generator<S>::StepEach(const std::vector<int>& codes, const RowsRef<S>& gaze_rows,
                                      const std::vector<DecodeState<S>*>& states) const {
  const size_t rows = codes.size();
  if (static_cast<size_t>(gaze_rows.rows()) != rows || states.size() != rows)
    throw std::invalid_argument("generator: " + std::to_string(rows) + " codes, " +
                                std::to_string(gaze_rows.rows()) + " gaze rows and " +
                                std::to_string(states.size()) + " decodings");
  for (const DecodeState<S>* state : states)
    if (state->position + 1 > config_.max_tokens) throw std::out_of_range("decoding past the position table");
  // Read only in this call, but the logits, which stay until the thread's next StepEach. A row per decoding;
  // they grow only, so batches whose decodings end one by one allocate nothing.
  thread_local KeptRows<S> x, normed, logits;
  thread_local BlockBuffers<S> block;
  thread_local std::vector<KvCache<S>*> caches;
  fusion_.ApplyInto(codes, gaze_rows, &x);
  Eigen::Map<Mat<S>> stream = x.View();
  for (size_t i = 0; i < rows; ++i)
    stream.row(static_cast<Eigen::Index>(i)) += position_.Row(states[i]->position);
  caches.resize(rows);
  for (size_t l = 0; l < blocks_.size(); ++l) {
    for (size_t i = 0; i < rows; ++i) caches[i] = &states[i]->caches[l];
    blocks_[l].StepEachInPlace(stream, caches, &block);
  }
  for (DecodeState<S>* state : states) ++state->position;
  final_norm_.ApplyInto(stream, &normed);
  head_.ApplyInto(normed.Output(), &logits);
  return logits.Output();
}

template <class S>
double Generator<S>::TokenFlops(int position) const {
  // Per layer: the q/k/v and output projections, the MLP, and attention over position + 1 keys.
  const double d = config_.dim;
  const double per_layer = 2 * d * 3 * d + 2 * d * d + 2 * 2 * d * 4 * d + 2 * 2 * d * (position + 1);
  return fusion_.Flops(1) + blocks_.size() * per_layer + 2 * d * (codes_ + 1);
}

template class Generator<float>;
template class Generator<double>;

}  // namespace gazecast::model
