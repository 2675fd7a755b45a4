// ParamBuffer: every parameter of a model in ONE contiguous vector (and its gradient in another),
// with a table of named tensors {name, shape, offset} so optimizers are one flat loop and
// checkpoints (safetensors) are written by name. Not a model: it knows no layer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/nn/views.hpp"

namespace inbetween::nn {

// One named tensor inside the flat buffer: elements [offset, offset + numel), row-major over shape.
struct TensorInfo {
  std::string name;            // e.g. "lstm.weight_ih" (docs/artn.md)
  std::vector<int64_t> shape;  // (out, in) for weights, (n) for biases
  size_t offset = 0;           // first element in data() / grad_data()
  size_t numel = 0;            // product of shape
};

template <class Scalar>
class ParamBuffer {
 public:
  // Tensors start on multiples of kAlignment elements (64 bytes for float). The gaps between
  // tensors are zero in values and grads and stay zero under every optimizer in core/nn.
  static constexpr size_t kAlignment = 16;

  // Declares a tensor; returns its index in tensors(). Only before finalize().
  size_t add(std::string name, std::vector<int64_t> shape);
  // Allocates values and grads (both zero). After this the table is fixed.
  void finalize();

  const std::vector<TensorInfo>& tensors() const { return tensors_; }
  // The tensor called name, or nullptr.
  const TensorInfo* find(std::string_view name) const;

  size_t size() const { return static_cast<size_t>(values_.size()); }
  Scalar* data() { return values_.data(); }
  const Scalar* data() const { return values_.data(); }
  Scalar* grad_data() { return grads_.data(); }
  const Scalar* grad_data() const { return grads_.data(); }
  Vector<Scalar>& values() { return values_; }
  const Vector<Scalar>& values() const { return values_; }
  Vector<Scalar>& grads() { return grads_; }
  const Vector<Scalar>& grads() const { return grads_; }

  // Views of tensor i: a 2-D tensor as its (rows, cols) row-major matrix, a 1-D tensor as a vector.
  RowMajorView<Scalar> matrix(size_t i) { return matrix_at(values_.data(), i); }
  ConstRowMajorView<Scalar> matrix(size_t i) const { return cmatrix_at(values_.data(), i); }
  RowMajorView<Scalar> grad_matrix(size_t i) { return matrix_at(grads_.data(), i); }
  VecView<Scalar> vector(size_t i) { return vector_at(values_.data(), i); }
  ConstVecView<Scalar> vector(size_t i) const { return cvector_at(values_.data(), i); }
  VecView<Scalar> grad_vector(size_t i) { return vector_at(grads_.data(), i); }

  // The one place gradients are zeroed; forward_backward accumulates (+=) into them.
  void zero_grad() { grads_.setZero(); }

 private:
  RowMajorView<Scalar> matrix_at(Scalar* base, size_t i) const;
  ConstRowMajorView<Scalar> cmatrix_at(const Scalar* base, size_t i) const;
  VecView<Scalar> vector_at(Scalar* base, size_t i) const;
  ConstVecView<Scalar> cvector_at(const Scalar* base, size_t i) const;

  std::vector<TensorInfo> tensors_;
  size_t next_offset_ = 0;
  bool finalized_ = false;
  Vector<Scalar> values_;
  Vector<Scalar> grads_;
};

extern template class ParamBuffer<float>;
extern template class ParamBuffer<double>;

}  // namespace inbetween::nn
