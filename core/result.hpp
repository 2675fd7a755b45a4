// Error values for everything read from outside (files, flags, UI fields).
// Recoverable errors are values (Status / Result<T>); programmer errors are assertions.
// Not for exceptions: nothing in core/ throws across its boundary.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace inbetween {

// An error message that names where the problem is ("file.bvh:12: expected '{'").
struct Error {
  std::string message;
};

// Success or an Error. [[nodiscard]]: a call whose Status is dropped is a compile warning;
// dropping one on purpose is written (void)call.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error e) : error_(std::move(e)) {}  // NOLINT: implicit by design
  static Status ok() { return {}; }
  bool is_ok() const { return !error_.has_value(); }
  explicit operator bool() const { return is_ok(); }
  const std::string& message() const {
    assert(error_);
    return error_->message;
  }

 private:
  std::optional<Error> error_;
};

// A value of type T or an Error (a small std::expected).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error e) : v_(std::move(e)) {}      // NOLINT: implicit by design
  bool is_ok() const { return v_.index() == 0; }
  explicit operator bool() const { return is_ok(); }
  T& value() & {
    assert(is_ok());
    return std::get<0>(v_);
  }
  const T& value() const& {
    assert(is_ok());
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(is_ok());
    return std::get<0>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  const std::string& message() const {
    assert(!is_ok());
    return std::get<1>(v_).message;
  }
  Error error() const { return std::get<1>(v_); }
  Status status() const { return is_ok() ? Status::ok() : Status(std::get<1>(v_)); }

 private:
  std::variant<T, Error> v_;
};

}  // namespace inbetween
