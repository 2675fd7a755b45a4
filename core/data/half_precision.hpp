// What narrower weights (fp16, bf16) do to ARTN's outputs: the measurement behind fp16 model files
// (`inbetween convert`: exact use needs every joint within 0.05 cm of fp32) and the fp16 inference
// snapshot that live regeneration uses. Not for: the conversion itself (half.hpp, model_file.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/io/model_file.hpp"

namespace inbetween {

// Largest allowed |Δ| of any joint coordinate, in cm after the inverse feature transform, between
// the outputs of narrower weights and fp32 for the narrower ones to be used as exact: the limit
// is set where the user sees it.
inline constexpr double kExactToleranceCm = 0.05;

// How far one way of running the network is from the exact float one over some windows.
struct HalfDrift {
  size_t windows = 0;
  double max_abs_normalized = 0;   // max over windows, frames 2 … f and features of |Δî|
  double mean_abs_normalized = 0;  // mean of the same
  double max_global_cm = 0;        // max |Δ| of a joint coordinate after the inverse transform
  bool within_tolerance() const { return max_global_cm < kExactToleranceCm; }
};

// A copy of `m` whose every network parameter is rounded to the nearest fp16, exactly what a
// model file saved with DType::kF16 holds after loading.
Model with_half_weights(const Model& m);

// The same with every parameter rounded to the nearest bfloat16 (8 significant bits; ties to even),
// for comparison (no model file stores bf16).
Model with_bf16_weights(const Model& m);

// ARTN of `candidate` against ARTN of `exact` (both exact float inference) on `windows` of `d`.
HalfDrift measure_drift(const Model& exact, const Model& candidate, const Dataset& d,
                        const std::vector<Window>& windows);

// The fp16 inference snapshot (TransitionGenerator with InferencePrecision::kHalf, one window at a
// time as the studio runs it) against exact float inference of the same model.
HalfDrift measure_snapshot_drift(const Model& m, const Dataset& d, const std::vector<Window>& windows);

}  // namespace inbetween
