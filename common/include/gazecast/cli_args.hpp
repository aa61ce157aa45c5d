// A small `--name value` / `--flag` parser shared by the subcommands.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gazecast {

class Args {
 public:
  // `valued` options take a value, `flags` do not; anything else is an error naming the option.
  Args(int argc, char** argv, const std::set<std::string>& valued, const std::set<std::string>& flags);

  bool Has(const std::string& name) const { return values_.count(name) > 0 || flags_.count(name) > 0; }
  std::string Get(const std::string& name, const std::string& fallback) const;
  std::string Require(const std::string& name) const;
  long GetInt(const std::string& name, long fallback) const;
  double GetDouble(const std::string& name, double fallback) const;
  const std::vector<std::string>& Positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

// Runs a program's body; an exception that escapes it becomes "name: what" on stderr and exit code 1.
int RunProgram(const char* name, const std::function<int()>& body);

}  // namespace gazecast
