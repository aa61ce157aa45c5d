// The on-disk trial format (docs/trial-format.md): one JSON file per trial, versioned.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

constexpr int kTrialFormatVersion = 1;
constexpr const char* kTrialFormatName = "gazecast-trial";
constexpr const char* kTrialFileSuffix = ".trial.json";

// Thrown for any file that is not a valid trial; what() names the file and the field.
class TrialFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string TrialToJsonText(const Trial& trial);
// `origin` names the source (a path) in error messages.
Trial TrialFromJsonText(const std::string& text, const std::string& origin);

void WriteTrial(const Trial& trial, const std::string& path);
Trial ReadTrial(const std::string& path);

// Checks the invariants every trial must hold; throws TrialFormatError naming `origin` and the field.
void ValidateTrial(const Trial& trial, const std::string& origin);

// The file name a trial gets inside a data set folder: <subject>_<motion>_<index>.trial.json
std::string TrialFileName(const Trial& trial, int index_within_motion);

// All *.trial.json files of a folder, sorted by name, each loaded and validated.
std::vector<Trial> LoadDataset(const std::string& dir);
std::vector<std::string> ListTrialFiles(const std::string& dir);

}  // namespace gazecast
