#include "gazecast/train/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gazecast/model/loss.hpp"
#include "gazecast/train/optimizer.hpp"

namespace gazecast::train {

using namespace model;

namespace {

using Clock = std::chrono::steady_clock;

// A stage's share of the run's progress: its steps done and, every log interval, one line with its loss.
class StageProgress {
 public:
  StageProgress(Progress* progress, const char* stage, int steps)
      : progress_(progress), stage_(stage), steps_(steps) {}

  void Report(int step, double loss, const char* extra = "") {
    const Clock::time_point now = Clock::now();
    if (progress_) {
      progress_->Done(stage_, step + 1 - reported_steps_, std::chrono::duration<double>(now - last_).count());
      char line[256];
      std::snprintf(line, sizeof line, "%s step %5d/%d  loss %.4f%s", stage_, step + 1, steps_, loss, extra);
      progress_->Line(line);
    }
    reported_steps_ = step + 1, last_ = now;
  }
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Progress* progress_;
  const char* stage_;
  int steps_, reported_steps_ = 0;
  Clock::time_point start_ = Clock::now(), last_ = start_;
};

AdamWOptions Schedule(double lr, double decay, const TrainOptions& o, int steps) {
  AdamWOptions a;
  a.lr = lr;
  a.weight_decay = decay;
  a.warmup_steps = std::min(o.warmup_steps, std::max(1, steps / 10));
  a.total_steps = steps;
  return a;
}

// A training trial as a sample sees it: augmented, with its onset found again (time warping moves it).
const PreparedTrial& Pick(const std::vector<PreparedTrial>& trials, Rng& rng) {
  return trials[rng.Int(0, static_cast<int>(trials.size()) - 1)];
}

PreparedTrial Augmented(const ForecastModel& m, const std::vector<PreparedTrial>& trials,
                        const AugmentOptions& o, Rng& rng) {
  for (int attempt = 0;; ++attempt) {
    const PreparedTrial& p = Pick(trials, rng);
    if (!o.Any()) return p;
    PreparedTrial out{Augment(p.trial, o, rng), -1};
    out.onset = DetectedOnset(out.trial, m.onset);
    if (out.onset >= 0) return out;
    if (attempt == 20) return p;  // augmentation that hides every reach: take the trial as it is
  }
}

// Gaze past token `cut` (1-based count of observed tokens) is replaced by the last observed gaze point.
Mat<float> HoldGazeAfter(const Mat<float>& gaze, int cut) {
  Mat<float> held = gaze;
  const auto last = gaze.block<1, kGazeFrameDims>(cut - 1, kGazeFeatureDims - kGazeFrameDims);
  for (int t = cut; t < gaze.rows(); ++t)
    for (int f = 0; f < kFramesPerCode; ++f) held.block<1, kGazeFrameDims>(t, kGazeFrameDims * f) = last;
  return held;
}

struct SequenceLoss {
  float loss = 0;
  int correct = 0, tokens = 0;
};

SequenceLoss GeneratorLoss(Generator<float>* gen, const ForecastModel& m, const TokenSequence& s,
                           const Mat<float>& gaze, Mat<float>* dlogits) {
  GeneratorInput<float> in{s.codes, gaze, s.objects};
  const Mat<float> logits = gen->Forward(in);
  std::vector<int> targets = s.codes;
  targets.push_back(gen->end_token());
  std::vector<float> weights(targets.size(), 1.0f);
  weights[targets.size() - 2] = static_cast<float>(m.generator_config.last_code_weight);
  SequenceLoss r;
  r.loss = WeightedCrossEntropy(logits, targets, weights, dlogits);
  for (size_t t = 0; t < targets.size(); ++t) {
    Eigen::Index best;
    logits.row(static_cast<Eigen::Index>(t)).maxCoeff(&best);
    r.correct += best == targets[t];
  }
  r.tokens = static_cast<int>(targets.size());
  return r;
}

}  // namespace

void FitNormalizer(ForecastModel* model, const std::vector<PreparedTrial>& train) {
  model->normalizer = Normalizer::Fit(NormalisationWindows(train, model->lead_frames));
}

nlohmann::json MeasureCodebook(const ForecastModel& m, const std::vector<PreparedTrial>& trials) {
  std::vector<int> counts(m.vq_config.codes, 0);
  for (const auto& p : trials)
    for (int c : Tokenise(m, p.trial, p.onset).codes) ++counts[c];
  const CodeUsage usage = MeasureCodeUsage(counts);
  return {{"perplexity", usage.perplexity}, {"dead_codes", usage.dead}, {"codes", m.vq_config.codes}};
}

nlohmann::json TrainVqVae(ForecastModel* model, const std::vector<PreparedTrial>& train,
                          const TrainOptions& o) {
  VqVae<float>& vq = *model->vqvae;
  Rng rng = Rng::Stream(o.seed, 1);
  {  // codebook initialised from encoder outputs, as T2M-GPT does
    Mat<float> encoded(0, model->vq_config.code_dim);
    for (int b = 0; b < std::max(o.vq_batch, 8); ++b) {
      const Mat<float> e = vq.encoder().Apply(
          RandomPoseWindow(*model, Augmented(*model, train, o.augment, rng).trial, o.vq_window, rng).input);
      Mat<float> joined(encoded.rows() + e.rows(), e.cols());
      joined << encoded, e;
      encoded.swap(joined);
    }
    vq.quantizer().InitFrom(encoded, rng);
  }
  AdamW<float> adam(Schedule(o.vq_lr, 0.0, o, o.vq_steps), vq.arena().size());
  StageProgress progress(o.progress, "vqvae", o.vq_steps);
  double recon_sum = 0, commit_sum = 0, total_sum = 0;
  int logged = 0;
  std::vector<int> counts(model->vq_config.codes, 0);
  nlohmann::json metrics;
  const int codes_per_window = o.vq_window / kFramesPerCode;
  for (int step = 0; step < o.vq_steps; ++step) {
    vq.arena().ZeroGrad();
    Mat<float> encoded(o.vq_batch * codes_per_window, model->vq_config.code_dim);
    std::vector<int> codes;
    for (int b = 0; b < o.vq_batch; ++b) {
      const PoseWindow w =
          RandomPoseWindow(*model, Augmented(*model, train, o.augment, rng).trial, o.vq_window, rng);
      const VqLoss<float> loss = vq.Forward(w.input, w.target);
      vq.Backward(1.0f / o.vq_batch);
      encoded.middleRows(b * codes_per_window, codes_per_window) = loss.encoded;
      codes.insert(codes.end(), loss.codes.begin(), loss.codes.end());
      recon_sum += loss.recon, commit_sum += loss.commitment + loss.embedding, total_sum += loss.total;
    }
    for (int c : codes) ++counts[c];
    ++logged;
    ClipGradNorm(&vq.arena(), o.clip_norm);
    adam.Update(&vq.arena(), step);
    if (model->vq_config.ema) vq.quantizer().EmaUpdate(encoded, codes, rng);
    if ((step + 1) % o.log_every == 0 || step + 1 == o.vq_steps) {
      const CodeUsage usage = MeasureCodeUsage(counts);
      char extra[96];
      std::snprintf(extra, sizeof extra, " (recon %.4f, vq %.4f, perplexity %.1f, unused %d)",
                    recon_sum / (logged * o.vq_batch), commit_sum / (logged * o.vq_batch), usage.perplexity,
                    usage.dead);
      progress.Report(step, total_sum / (logged * o.vq_batch), extra);
      if (!metrics.contains("first_loss")) metrics["first_loss"] = total_sum / (logged * o.vq_batch);
      metrics["final_loss"] = total_sum / (logged * o.vq_batch);
      metrics["final_recon_loss"] = recon_sum / (logged * o.vq_batch);
      recon_sum = commit_sum = total_sum = 0, logged = 0;
      std::fill(counts.begin(), counts.end(), 0);
    }
  }
  const double seconds = progress.Seconds();
  metrics["steps"] = o.vq_steps;
  metrics["seconds"] = seconds;
  metrics["frames_per_second"] = static_cast<double>(o.vq_steps) * o.vq_batch * o.vq_window / seconds;
  metrics["codebook_train"] = MeasureCodebook(*model, train);
  return metrics;
}

nlohmann::json TrainGenerator(ForecastModel* model, const std::vector<PreparedTrial>& train,
                              const std::vector<PreparedTrial>& held_out, const TrainOptions& o) {
  Generator<float>& gen = *model->generator;
  Rng rng = Rng::Stream(o.seed, 2);
  const int max_codes = model->generator_config.max_tokens - 1;
  AdamW<float> adam(Schedule(o.generator_lr, o.weight_decay, o, o.generator_steps), gen.arena().size());
  StageProgress progress(o.progress, "generator", o.generator_steps);
  double loss_sum = 0;
  long tokens = 0, correct = 0, total_tokens = 0;
  int logged = 0;
  nlohmann::json metrics;
  for (int step = 0; step < o.generator_steps; ++step) {
    gen.arena().ZeroGrad();
    for (int b = 0; b < o.generator_batch; ++b) {
      TokenSequence s;
      do {
        const PreparedTrial p = Augmented(*model, train, o.augment, rng);
        s = Tokenise(*model, p.trial, p.onset - rng.Int(-o.late_start_frames, model->lead_frames));
      } while (s.codes.empty() || static_cast<int>(s.codes.size()) > max_codes);
      const int cut = rng.Int(1, static_cast<int>(s.codes.size()));
      Mat<float> dlogits;
      const SequenceLoss l = GeneratorLoss(&gen, *model, s, HoldGazeAfter(s.gaze, cut), &dlogits);
      gen.Backward(dlogits / static_cast<float>(o.generator_batch));
      loss_sum += l.loss, correct += l.correct, tokens += l.tokens;
    }
    ++logged;
    ClipGradNorm(&gen.arena(), o.clip_norm);
    adam.Update(&gen.arena(), step);
    if ((step + 1) % o.log_every == 0 || step + 1 == o.generator_steps) {
      char extra[64];
      std::snprintf(extra, sizeof extra, " (token accuracy %.3f)", static_cast<double>(correct) / tokens);
      progress.Report(step, loss_sum / (logged * o.generator_batch), extra);
      if (!metrics.contains("first_loss")) metrics["first_loss"] = loss_sum / (logged * o.generator_batch);
      metrics["final_loss"] = loss_sum / (logged * o.generator_batch);
      metrics["final_token_accuracy"] = static_cast<double>(correct) / tokens;
      total_tokens += tokens;
      loss_sum = 0, tokens = correct = 0, logged = 0;
    }
  }
  const double seconds = progress.Seconds();
  metrics["steps"] = o.generator_steps;
  metrics["trials"] = train.size();
  metrics["seconds"] = seconds;
  metrics["tokens_per_second"] = static_cast<double>(total_tokens) / seconds;
  if (!held_out.empty()) metrics.update(HeldOutGeneratorLoss(model, held_out));
  return metrics;
}

nlohmann::json HeldOutGeneratorLoss(ForecastModel* model, const std::vector<PreparedTrial>& held_out) {
  double loss = 0;
  long right = 0, count = 0, sequences = 0;
  for (const auto& t : held_out) {
    const TokenSequence s = Tokenise(*model, t.trial, t.onset);
    if (static_cast<int>(s.codes.size()) >= model->generator_config.max_tokens) continue;
    const SequenceLoss l = GeneratorLoss(model->generator.get(), *model, s,
                                         HoldGazeAfter(s.gaze, static_cast<int>(s.codes.size())), nullptr);
    loss += l.loss, right += l.correct, count += l.tokens, ++sequences;
  }
  nlohmann::json metrics = {{"held_out_sequences", sequences}};
  if (sequences > 0) {
    metrics["held_out_loss"] = loss / sequences;
    metrics["held_out_token_accuracy"] = static_cast<double>(right) / count;
  }
  return metrics;
}

}  // namespace gazecast::train
