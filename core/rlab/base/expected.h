// Error values for input problems (files, flags, scenes). core never exits or prints:
// a function that can fail on user input returns Expected<T> (or Status) whose message
// names the input and the problem in one line, e.g. "bunny.obj: face 12 has index 99 >= 50".
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace rlab {

struct Error {
  std::string message;
};

template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}
  Expected(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(v_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(v_));
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const std::string& error() const {
    assert(!ok());
    return std::get<1>(v_).message;
  }

 private:
  std::variant<T, Error> v_;
};

struct Ok {};
using Status = Expected<Ok>;

inline Status ok_status() { return Ok{}; }
inline Error make_error(std::string message) { return Error{std::move(message)}; }

}  // namespace rlab
