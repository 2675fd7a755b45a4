// ParamBuffer: table bookkeeping (aligned offsets in declaration order) and the row-major /
// vector views of each tensor (see param_buffer.hpp).
#include "core/nn/param_buffer.hpp"

#include <cassert>
#include <utility>

namespace inbetween::nn {

template <class Scalar>
size_t ParamBuffer<Scalar>::add(std::string name, std::vector<int64_t> shape) {
  assert(!finalized_);
  assert(!shape.empty() && shape.size() <= 2);
  TensorInfo info;
  info.name = std::move(name);
  info.numel = 1;
  for (int64_t d : shape) {
    assert(d > 0);
    info.numel *= static_cast<size_t>(d);
  }
  info.shape = std::move(shape);
  info.offset = next_offset_;
  next_offset_ = (info.offset + info.numel + kAlignment - 1) / kAlignment * kAlignment;
  tensors_.push_back(std::move(info));
  return tensors_.size() - 1;
}

template <class Scalar>
void ParamBuffer<Scalar>::finalize() {
  assert(!finalized_);
  finalized_ = true;
  values_ = Vector<Scalar>::Zero(static_cast<Index>(next_offset_));
  grads_ = Vector<Scalar>::Zero(static_cast<Index>(next_offset_));
}

template <class Scalar>
const TensorInfo* ParamBuffer<Scalar>::find(std::string_view name) const {
  for (const TensorInfo& t : tensors_)
    if (t.name == name) return &t;
  return nullptr;
}

template <class Scalar>
RowMajorView<Scalar> ParamBuffer<Scalar>::matrix_at(Scalar* base, size_t i) const {
  const TensorInfo& t = tensors_.at(i);
  assert(t.shape.size() == 2);
  return RowMajorView<Scalar>(base + t.offset, t.shape[0], t.shape[1],
                              Eigen::OuterStride<>(t.shape[1]));
}

template <class Scalar>
ConstRowMajorView<Scalar> ParamBuffer<Scalar>::cmatrix_at(const Scalar* base, size_t i) const {
  const TensorInfo& t = tensors_.at(i);
  assert(t.shape.size() == 2);
  return ConstRowMajorView<Scalar>(base + t.offset, t.shape[0], t.shape[1],
                                   Eigen::OuterStride<>(t.shape[1]));
}

template <class Scalar>
VecView<Scalar> ParamBuffer<Scalar>::vector_at(Scalar* base, size_t i) const {
  const TensorInfo& t = tensors_.at(i);
  return VecView<Scalar>(base + t.offset, static_cast<Index>(t.numel));
}

template <class Scalar>
ConstVecView<Scalar> ParamBuffer<Scalar>::cvector_at(const Scalar* base, size_t i) const {
  const TensorInfo& t = tensors_.at(i);
  return ConstVecView<Scalar>(base + t.offset, static_cast<Index>(t.numel));
}

template class ParamBuffer<float>;
template class ParamBuffer<double>;

}  // namespace inbetween::nn
