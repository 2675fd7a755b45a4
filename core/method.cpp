// The methods' names (see method.hpp).
#include "core/method.hpp"

#include <cctype>

namespace inbetween {
namespace {

const MethodNames& names_of(Method m) {
  for (const MethodNames& n : kMethodNames)
    if (n.method == m) return n;
  return kMethodNames[0];  // unreachable: every Method has a row
}

bool same_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

}  // namespace

const char* method_key(Method m) { return names_of(m).key; }
const char* method_name(Method m) { return names_of(m).label; }

std::optional<Method> parse_method(std::string_view text) {
  for (const MethodNames& n : kMethodNames)
    if (same_ignoring_case(text, n.key) || (*n.alias && same_ignoring_case(text, n.alias))) return n.method;
  return std::nullopt;
}

std::string method_choices(bool with_ground_truth) {
  std::string out;
  for (const MethodNames& n : kMethodNames) {
    if (n.method == Method::kGroundTruth && !with_ground_truth) continue;
    out += (out.empty() ? "" : ", ") + std::string(n.key);
  }
  return out;
}

}  // namespace inbetween
