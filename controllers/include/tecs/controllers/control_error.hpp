#pragma once
// The error a control law throws for input it must not turn into a command: a non-finite
// sensor, a maneuver it cannot fly, a call out of lifecycle order. The message names the tick
// and the field.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tecs::controllers {

class ControlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! A reel controller or crawler planner asked for by a name no implementation has: bad input.
class UnknownImplementation : public ControlError {
 public:
  using ControlError::ControlError;
};

//! Throws ControlError "tick K: WHAT is not finite (VALUE)" unless value is finite.
void require_finite(double value, std::int64_t tick, const std::string& what);
//! The same for a name known at compile time: the string is made only for the error (a check
//! on every tick allocates nothing).
inline void require_finite(double value, std::int64_t tick, const char* what) {
  if (!std::isfinite(value)) require_finite(value, tick, std::string(what));
}
//! The same with the name made by describe() only when the value is not finite: a check on
//! every tick builds no string.
template <typename Describe>
requires std::is_invocable_r_v<std::string, const Describe&>
void require_finite(double value, std::int64_t tick, const Describe& describe) {
  if (!std::isfinite(value)) require_finite(value, tick, describe());
}

}  // namespace tecs::controllers
