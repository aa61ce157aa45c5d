#include "gazecast/eval/protocol.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace gazecast::eval {

namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::vector<std::string>> SubjectFolds(const std::vector<Trial>& trials, int folds) {
  std::set<std::string> names;
  for (const auto& t : trials) names.insert(t.subject);
  const std::vector<std::string> ordered(names.begin(), names.end());
  const int n = static_cast<int>(ordered.size());
  if (folds < 2 || folds > n)
    throw std::invalid_argument("need 2 to " + std::to_string(n) + " folds for " + std::to_string(n) +
                                " subjects, got " + std::to_string(folds));
  std::vector<std::vector<std::string>> out(folds);
  for (int k = 0, next = 0; k < folds; ++k) {
    const int size = n / folds + (k < n % folds ? 1 : 0);
    for (int i = 0; i < size; ++i) out[k].push_back(ordered[next++]);
  }
  return out;
}

std::vector<EvalSplit> MakeSplits(const std::string& setting, const std::vector<Trial>& trials,
                                  const std::vector<std::vector<std::string>>& folds,
                                  const std::vector<std::string>& held_out_motions, int run_folds) {
  if (!Contains(kSettings, setting)) throw std::invalid_argument("unknown setting " + setting);
  const int used = run_folds <= 0 ? static_cast<int>(folds.size())
                                  : std::min<int>(run_folds, static_cast<int>(folds.size()));
  const bool cross_subject = setting != "CM";
  const bool cross_motion = setting != "CS";
  auto group = [&](int k) {
    TestGroup g;
    g.fold = k;
    g.subjects = folds[k];
    for (const auto& t : trials)
      if (Contains(folds[k], t.subject) && (!cross_motion || Contains(held_out_motions, t.motion)))
        g.trials.push_back(t);
    return g;
  };
  auto training = [&](EvalSplit* s, const std::vector<std::string>& excluded_subjects) {
    std::set<std::string> names;
    for (const auto& t : trials) {
      if (Contains(excluded_subjects, t.subject)) continue;
      if (cross_motion && Contains(held_out_motions, t.motion)) continue;
      s->train.push_back(t);
      names.insert(t.subject);
    }
    s->train_subjects.assign(names.begin(), names.end());
  };
  std::vector<EvalSplit> out;
  if (cross_subject) {
    for (int k = 0; k < used; ++k) {
      EvalSplit s;
      s.setting = setting, s.index = k;
      training(&s, folds[k]);
      s.tests.push_back(group(k));
      out.push_back(std::move(s));
    }
  } else {
    EvalSplit s;
    s.setting = setting;
    training(&s, {});
    for (int k = 0; k < static_cast<int>(folds.size()); ++k) s.tests.push_back(group(k));  // testing is cheap
    out.push_back(std::move(s));
  }
  for (const auto& s : out) CheckNoLeak(s, held_out_motions);
  return out;
}

void CheckNoLeak(const EvalSplit& split, const std::vector<std::string>& held_out_motions) {
  const bool cross_subject = split.setting != "CM";
  const bool cross_motion = split.setting != "CS";
  std::set<std::string> test_subjects;
  for (const auto& g : split.tests)
    for (const auto& t : g.trials) {
      test_subjects.insert(t.subject);
      if (cross_motion && !Contains(held_out_motions, t.motion))
        throw std::logic_error(split.setting + ": test trial of a training motion " + t.motion);
    }
  for (const auto& t : split.train) {
    if (cross_subject && test_subjects.count(t.subject))
      throw std::logic_error(split.setting + ": training trial of test subject " + t.subject);
    if (cross_motion && Contains(held_out_motions, t.motion))
      throw std::logic_error(split.setting + ": training trial of held-out motion " + t.motion);
  }
}

}  // namespace gazecast::eval
