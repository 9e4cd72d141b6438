// The one way the libraries say "this could not be done, and why" for an expected failure: an
// unreachable pose, an action the rules do not allow, a plan the cell cannot execute, a control
// the run refuses in its present state. The caller decides what to do with it. Bad input from a
// user or a file and broken invariants stay exceptions (common/check.h).
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "common/check.h"

namespace busboy {

template <typename T>
struct [[nodiscard]] Result {
  std::optional<T> value;
  std::string reason;  // why not, when there is no value; empty otherwise

  static Result success(T v) { return Result{std::move(v), {}}; }
  static Result refused(std::string why) { return Result{std::nullopt, std::move(why)}; }

  bool ok() const { return value.has_value(); }
  explicit operator bool() const { return ok(); }
  // Reading the value of a refusal is a bug: it names the reason.
  const T& operator*() const {
    BUSBOY_CHECK(value.has_value(), "a refused result was read: " + reason);
    return *value;
  }
  T& operator*() {
    BUSBOY_CHECK(value.has_value(), "a refused result was read: " + reason);
    return *value;
  }
  const T* operator->() const { return &**this; }
  T* operator->() { return &**this; }
};

// Done, or refused with a reason.
template <>
struct [[nodiscard]] Result<void> {
  bool done = true;
  std::string reason;  // why not, when not done

  static Result success() { return {}; }
  static Result refused(std::string why) { return Result{false, std::move(why)}; }

  bool ok() const { return done; }
  explicit operator bool() const { return done; }
};

}  // namespace busboy
