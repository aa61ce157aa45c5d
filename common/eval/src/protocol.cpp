#include "gazecast/eval/protocol.hpp"

#include <algorithm>
#include <map>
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

namespace {

std::vector<EvalSplit> LeaveOneStyleOut(const std::vector<Trial>& trials) {
  std::map<std::string, std::set<std::string>> subjects_of;  // source → subjects
  for (const auto& t : trials) subjects_of[t.source].insert(t.subject);
  if (subjects_of.size() < 2)
    throw std::invalid_argument("LOSO needs trials of at least two sources, got " +
                                std::to_string(subjects_of.size()));
  std::vector<EvalSplit> out;
  int index = 0;
  for (const auto& [source, names] : subjects_of) {
    const std::vector<std::string> ordered(names.begin(), names.end());
    const size_t tested = std::max<size_t>(1, ordered.size() / 3);
    if (ordered.size() < 2) throw std::invalid_argument("LOSO: source " + source + " has a single subject");
    const std::vector<std::string> test(ordered.end() - tested, ordered.end());
    TestGroup g;
    g.fold = index;
    g.subjects = test;
    for (const auto& t : trials)
      if (t.source == source && Contains(test, t.subject)) g.trials.push_back(t);
    for (bool same_source : {true, false}) {
      EvalSplit s;
      s.setting = same_source ? "LOSO-in" : "LOSO-out";
      s.index = index;
      std::set<std::string> train_names;
      for (const auto& t : trials)
        if ((t.source == source) == same_source && !Contains(test, t.subject)) {
          s.train.push_back(t);
          train_names.insert(t.subject);
        }
      s.train_subjects.assign(train_names.begin(), train_names.end());
      s.tests.push_back(g);
      out.push_back(std::move(s));
    }
    ++index;
  }
  return out;
}

}  // namespace

std::vector<EvalSplit> MakeSplits(const std::string& setting, const std::vector<Trial>& trials,
                                  const std::vector<std::vector<std::string>>& folds,
                                  const std::vector<std::string>& held_out_motions, int run_folds) {
  if (!Contains(kSettings, setting)) throw std::invalid_argument("unknown setting " + setting);
  if (setting == "LOSO") {
    auto out = LeaveOneStyleOut(trials);
    for (const auto& s : out) CheckNoLeak(s, held_out_motions);
    return out;
  }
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
  const bool loso = split.setting.rfind("LOSO", 0) == 0;
  const bool cross_subject = split.setting != "CM";
  const bool cross_motion = split.setting == "CM" || split.setting == "CSM";
  if (loso) {
    std::set<std::string> sources;
    for (const auto& g : split.tests)
      for (const auto& t : g.trials) sources.insert(t.source);
    for (const auto& t : split.train)
      if ((split.setting == "LOSO-out") == (sources.count(t.source) > 0))
        throw std::logic_error(split.setting + ": training trial of source " + t.source);
  }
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
