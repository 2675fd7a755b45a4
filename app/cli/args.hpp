// Command-line parsing shared by the `inbetween` subcommands: --flag value, --flag=value,
// boolean switches and positionals. Every error names the flag. Not for: what a flag means.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace inbetween::cli {

class Args {
 public:
  // `value_flags` take a value ("--frames 30"); `switches` take none ("--json").
  // Unknown flags are errors.
  static Result<Args> parse(const std::vector<std::string>& argv, const std::set<std::string>& value_flags,
                            const std::set<std::string>& switches);

  bool has(const std::string& flag) const { return values_.count(flag) || switches_.count(flag); }
  const std::vector<std::string>& positionals() const { return positionals_; }
  std::optional<std::string> get(const std::string& flag) const;
  std::string get_or(const std::string& flag, const std::string& fallback) const;
  // Integer / real flags with a range; errors name the flag and the bad text.
  Result<long> get_int(const std::string& flag, long fallback, long min, long max) const;
  Result<double> get_real(const std::string& flag, double fallback, double min, double max) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
  std::vector<std::string> positionals_;
};

}  // namespace inbetween::cli
