// The paper's evaluation settings as splits of a data set (DESIGN.md, Evaluation):
// - CS: subjects in name order form `folds` contiguous groups; fold k trains on every trial not in group k
//   (subjects in no group too) and tests on every trial of group k.
// - CM: one training set, every subject's trials of the motions not held out; it is tested on the held-out
//   motions of each group, so its spread over folds is over test groups (one set of models).
// - CSM: fold k trains on the other groups' trials of the motions not held out and tests on group k's
//   trials of the held-out motions.
// - LOSO (leave one style out): per source (Trial::source, e.g. "synthetic/varied"), the last third of its
//   subjects (at least one) are tested twice, by models trained on the source's other subjects (setting
//   "LOSO-in") and by models trained on every subject of the other sources ("LOSO-out"); the ratio of the
//   two is what a style the training never saw costs. Needs at least two sources.
#pragma once

#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast::eval {

inline const std::vector<std::string> kSettings = {"CS", "CM", "CSM", "LOSO"};
inline const std::vector<std::string> kHeldOutMotions = {"pick_book", "write_on_paper"};

struct TestGroup {
  int fold = 0;
  std::vector<std::string> subjects;
  std::vector<Trial> trials;
};

// One training set and the test groups its models are measured on.
struct EvalSplit {
  std::string setting;
  int index = 0;  // the fold (CS, CSM) or 0 (CM)
  std::vector<std::string> train_subjects;
  std::vector<Trial> train;
  std::vector<TestGroup> tests;
};

// Subjects in name order, split into `folds` contiguous groups (sizes differ by at most one).
std::vector<std::vector<std::string>> SubjectFolds(const std::vector<Trial>& trials, int folds);

// The splits of a setting; CS and CSM make only their first `run_folds` folds (all if run_folds <= 0), CM
// always tests on every group (its one training set is needed anyway). LOSO makes "LOSO-in" and "LOSO-out"
// splits, one of each per source.
std::vector<EvalSplit> MakeSplits(const std::string& setting, const std::vector<Trial>& trials,
                                  const std::vector<std::vector<std::string>>& folds,
                                  const std::vector<std::string>& held_out_motions, int run_folds);

// Throws std::logic_error if a training trial belongs to a test subject (CS, CSM) or has a held-out motion
// (CM, CSM), or if a test trial of CM/CSM has a motion that is not held out.
void CheckNoLeak(const EvalSplit& split, const std::vector<std::string>& held_out_motions);

}  // namespace gazecast::eval
