// The methods a transition can be made with (paper §4: INTER, ARTN, ARTN+; HERMITE is this
// project's cubic baseline, SLERP what a DCC does between two keys, core/slerp.hpp) and ground truth, with the one table of their names: the key every
// command line and JSON output uses, the label panes and tables print, and the old spellings
// still accepted. Not for: how a method computes its frames (inter, hermite, transition) or its
// colour (render/methods.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace inbetween {

// Values are stable ids (stored nowhere, but arrays of render/ and the evaluation index them).
enum class Method { kInter = 0, kArtn = 1, kArtnPlus = 2, kHermite = 3, kGroundTruth = 4, kSlerp = 5 };
inline constexpr int kMethodIds = 6;  // every Method value, ground truth included

struct MethodNames {
  Method method;
  const char* key;    // command line and JSON: "gt", "inter", "hermite", "artn", "artnplus"
  const char* label;  // panes, tables, plots: "Ground truth", "INTER", ...
  const char* alias;  // an older spelling still accepted ("artn+"), or ""
};

// In the order a user reads them (ground truth, the classical baselines, the network).
inline constexpr MethodNames kMethodNames[kMethodIds] = {
    {Method::kGroundTruth, "gt", "Ground truth", "truth"},
    {Method::kInter, "inter", "INTER", "linear"},
    {Method::kHermite, "hermite", "HERMITE", ""},
    {Method::kSlerp, "slerp", "SLERP", ""},
    {Method::kArtn, "artn", "ARTN", ""},
    {Method::kArtnPlus, "artnplus", "ARTN+", "artn+"},
};

const char* method_key(Method m);   // "inter", "artnplus", ...
const char* method_name(Method m);  // "INTER", "ARTN+", ...
// A key or alias, case-insensitive; nullopt for anything else.
std::optional<Method> parse_method(std::string_view text);
// "gt, inter, hermite, artn, artnplus" (for error messages and help).
std::string method_choices(bool with_ground_truth = true);

}  // namespace inbetween
