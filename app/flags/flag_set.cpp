// CLI11 behind the project's flag conventions (see flag_set.hpp): checks that give our messages,
// help laid out as "  --flag VALUE   what it does (default X)", parse errors named by flag.
#include "app/flags/flag_set.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

namespace inbetween::flags {

namespace {

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : separator) + item;
  return s;
}

// "[min, max]" for range messages.
template <class T>
std::string range_text(T min, T max) {
  auto show = [](T v) {
    if constexpr (std::is_integral_v<T>) return std::to_string(v);
    else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", v);
      return std::string(buf);
    }
  };
  return "[" + show(min) + ", " + show(max) + "]";
}

CLI::Validator whole_check(long min, long max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const long n = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE) return "'" + text + "' is not a whole number";
        if (n < min || n > max) return text + " is out of range " + range_text(min, max);
        return "";
      },
      "");
}

CLI::Validator real_check(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x)) return "'" + text + "' is not a number";
        if (x < min || x > max) return text + " is out of range " + range_text(min, max);
        return "";
      },
      "");
}

// Help lines: the flag, its value name, then the description with the default appended; no
// usage line of CLI11's own (the command's about text has the usage) and no type names.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    column_width(28);
    label("Positionals", "arguments");
  }
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
  std::string make_description(const CLI::App* app) const override { return app->get_description() + "\n"; }
  std::string make_option_opts(const CLI::Option* opt) const override {
    if (opt->get_type_size() == 0) return "";
    std::string s = " " + opt->get_type_name();
    if (opt->get_expected_max() == CLI::detail::expected_max_vector_size) s += "...";
    return s;
  }
  std::string make_option_desc(const CLI::Option* opt) const override {
    std::string s = opt->get_description();
    if (!opt->get_default_str().empty()) s += " (default " + opt->get_default_str() + ")";
    return s;
  }
};

}  // namespace

FlagSet::FlagSet(std::string program, std::string about) : app_(std::make_unique<CLI::App>(std::move(about), std::move(program))) {
  app_->formatter(std::make_shared<HelpFormatter>());
  app_->option_defaults()->group("flags")->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app_->set_help_flag("-h,--help", "print this help and exit");
  app_->allow_extras();  // reported by parse() in our words
}

CLI::Option* FlagSet::whole(const std::string& flag, int& value, long min, long max, const std::string& help) {
  max = std::min<long>(max, INT_MAX);
  min = std::max<long>(min, INT_MIN);
  return app_->add_option(flag, value, help)->check(whole_check(min, max))->capture_default_str()->type_name("N");
}

CLI::Option* FlagSet::whole(const std::string& flag, long& value, long min, long max, const std::string& help) {
  return app_->add_option(flag, value, help)->check(whole_check(min, max))->capture_default_str()->type_name("N");
}

CLI::Option* FlagSet::real(const std::string& flag, double& value, double min, double max, const std::string& help) {
  return app_->add_option(flag, value, help)->check(real_check(min, max))->capture_default_str()->type_name("X");
}

CLI::Option* FlagSet::text(const std::string& flag, std::string& value, const std::string& value_name,
                           const std::string& help) {
  CLI::Option* o = app_->add_option(flag, value, help);
  if (!value.empty()) o->capture_default_str();
  return o->type_name(value_name);
}

CLI::Option* FlagSet::checked(const std::string& flag, std::string& value, const std::string& value_name,
                              TextCheck check, const std::string& help) {
  CLI::Option* o = text(flag, value, value_name, help);
  o->check(CLI::Validator([check](std::string& t) { return check(t); }, ""));
  return o;
}

CLI::Option* FlagSet::repeated(const std::string& flag, std::vector<std::string>& values,
                               const std::string& value_name, const std::string& help) {
  CLI::Option* o = app_->add_option(flag, values, help)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  o->expected(1);  // one value per occurrence: --clip A --clip B
  o->allow_extra_args(false);
  return o->type_name(value_name);
}

CLI::Option* FlagSet::choice(const std::string& flag, std::string& value, const std::vector<std::string>& choices,
                             const std::string& help) {
  return checked(
      flag, value, joined(choices, "|"),
      [choices](const std::string& t) {
        for (const auto& c : choices)
          if (t == c) return std::string();
        return "'" + t + "' is not one of " + joined(choices, ", ");
      },
      help);
}

CLI::Option* FlagSet::on_off(const std::string& flag, bool& value, const std::string& help) {
  auto text_of = [](bool on) { return std::string(on ? "on" : "off"); };
  CLI::Option* o = app_->add_option_function<std::string>(
      flag, [&value](const std::string& t) { value = t == "on"; }, help);
  o->check(CLI::Validator(
      [](std::string& t) { return t == "on" || t == "off" ? std::string() : "'" + t + "' is not one of on, off"; }, ""));
  o->default_str(text_of(value));
  return o->type_name("on|off");
}

CLI::Option* FlagSet::toggle(const std::string& flag, bool& value, const std::string& help) {
  return app_->add_flag(flag, value, help)->disable_flag_override();
}

void FlagSet::positionals(const std::string& name, std::vector<std::string>& values, const std::string& help) {
  app_->add_option(name, values, help)->type_name("")->group("arguments");
}

Result<Parsed> FlagSet::parse(const std::vector<std::string>& argv) {
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 reads from the back
  try {
    app_->parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return Parsed::kHelp;
  } catch (const CLI::ValidationError& e) {
    return Error{std::string("flag ") + e.what()};  // "--frames: 'abc' is not a whole number"
  } catch (const CLI::ArgumentMismatch& e) {
    const std::string what = e.what();
    const size_t colon = what.find(':');
    if (what.find("disallowed flag override") != std::string::npos)
      return Error{"flag --" + what.substr(0, what.find(' ')) + " takes no value"};
    if (colon != std::string::npos && what.find("missing") != std::string::npos)
      return Error{"flag " + what.substr(0, colon) + " needs a value"};
    return Error{"flag " + what};
  } catch (const CLI::ParseError& e) {
    return Error{e.what()};
  }
  for (const std::string& extra : app_->remaining()) {
    if (extra.size() > 1 && extra[0] == '-') return Error{"unknown flag " + extra.substr(0, extra.find('=')) + " (see --help)"};
    return Error{"unexpected argument '" + extra + "' (see --help)"};
  }
  return Parsed::kRun;
}

bool FlagSet::given(const std::string& flag) const {
  const CLI::Option* o = app_->get_option_no_throw(flag);
  assert(o && "given() asks about a flag that was never declared");
  return o && o->count() > 0;
}

std::string FlagSet::help() const { return app_->help(); }

}  // namespace inbetween::flags
