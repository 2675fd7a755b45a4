// One program's command-line flags, each declared once (CLI11): its variable and default, its
// range or choices, its help line. Help is generated from the declarations; errors name the flag
// ("flag --frames: 'abc' is not a whole number"). Shared by `inbetween` and `inbetween-studio`.
// Not for: what a flag means to a command (each command declares its own).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace inbetween::flags {

// What parse() found: go on, or the user asked for --help.
enum class Parsed { kRun, kHelp };

// Checks one flag's text: "" when it is good, else the reason ("'x' is not one of a, b").
using TextCheck = std::function<std::string(const std::string&)>;

class FlagSet {
 public:
  // `program` as the user types it ("inbetween train"); `about`: the usage lines and the
  // description printed above the generated list of flags.
  FlagSet(std::string program, std::string about);

  // A value flag. `value` holds the default before parse() and the given value after it; the help
  // shows the default unless `default_text` replaces it ("128; --paper: 512"), or "" hides it.
  // Whole numbers and reals are checked against [min, max].
  CLI::Option* whole(const std::string& flag, int& value, long min, long max, const std::string& help);
  CLI::Option* whole(const std::string& flag, long& value, long min, long max, const std::string& help);
  CLI::Option* real(const std::string& flag, double& value, double min, double max, const std::string& help);
  // Text (a path, a name). `value_name` is shown in the help ("FILE", "NAME").
  CLI::Option* text(const std::string& flag, std::string& value, const std::string& value_name,
                    const std::string& help);
  // Text checked by `check` before anything else reads it.
  CLI::Option* checked(const std::string& flag, std::string& value, const std::string& value_name,
                       TextCheck check, const std::string& help);
  // Repeatable text flag (--clip A --clip B), in the order given.
  CLI::Option* repeated(const std::string& flag, std::vector<std::string>& values, const std::string& value_name,
                        const std::string& help);
  // One of `choices`, exactly as written.
  CLI::Option* choice(const std::string& flag, std::string& value, const std::vector<std::string>& choices,
                      const std::string& help);
  // on | off.
  CLI::Option* on_off(const std::string& flag, bool& value, const std::string& help);
  // A switch: no value ("--json"); `--json=x` is an error.
  CLI::Option* toggle(const std::string& flag, bool& value, const std::string& help);
  // The positional arguments (any number), e.g. DIR_OR_BVH....
  void positionals(const std::string& name, std::vector<std::string>& values, const std::string& help);

  // Reads argv (without the program and command names). Errors name the flag.
  Result<Parsed> parse(const std::vector<std::string>& argv);
  // True when `flag` was on the command line (so a default that depends on others can be set).
  bool given(const std::string& flag) const;
  std::string help() const;

 private:
  std::unique_ptr<CLI::App> app_;
};

}  // namespace inbetween::flags
