// Implementation of the shared command-line parser (see args.hpp).
#include "app/cli/args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace inbetween::cli {

Result<Args> Args::parse(const std::vector<std::string>& argv, const std::set<std::string>& value_flags,
                         const std::set<std::string>& switches) {
  Args a;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    if (s.size() > 2 && s.rfind("--", 0) == 0) {
      std::string flag = s, value;
      bool has_inline = false;
      if (auto eq = s.find('='); eq != std::string::npos) {
        flag = s.substr(0, eq);
        value = s.substr(eq + 1);
        has_inline = true;
      }
      if (switches.count(flag)) {
        if (has_inline) return Error{"flag " + flag + " takes no value"};
        a.switches_.insert(flag);
      } else if (value_flags.count(flag)) {
        if (!has_inline) {
          if (i + 1 >= argv.size()) return Error{"flag " + flag + " needs a value"};
          value = argv[++i];
        }
        a.values_[flag] = value;
      } else {
        return Error{"unknown flag " + flag + " (see --help)"};
      }
    } else {
      a.positionals_.push_back(s);
    }
  }
  return a;
}

std::optional<std::string> Args::get(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::get_or(const std::string& flag, const std::string& fallback) const {
  return get(flag).value_or(fallback);
}

Result<long> Args::get_int(const std::string& flag, long fallback, long min, long max) const {
  auto v = get(flag);
  if (!v) return fallback;
  errno = 0;
  char* end = nullptr;
  long n = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno == ERANGE)
    return Error{"flag " + flag + ": '" + *v + "' is not a whole number"};
  if (n < min || n > max)
    return Error{"flag " + flag + ": " + *v + " is out of range [" + std::to_string(min) + ", " +
                 std::to_string(max) + "]"};
  return n;
}

Result<double> Args::get_real(const std::string& flag, double fallback, double min, double max) const {
  auto v = get(flag);
  if (!v) return fallback;
  errno = 0;
  char* end = nullptr;
  double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    return Error{"flag " + flag + ": '" + *v + "' is not a number"};
  if (x < min || x > max)
    return Error{"flag " + flag + ": " + *v + " is out of range [" + std::to_string(min) + ", " +
                 std::to_string(max) + "]"};
  return x;
}

}  // namespace inbetween::cli
