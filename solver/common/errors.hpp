#pragma once
// The two failure kinds every entry point distinguishes:
//   InputError     -> exit 2: the message names the option/key and its allowed range;
//   NumericalError -> exit 3: the message names the guard that tripped and the step.
#include <stdexcept>
#include <string>

namespace pcrit {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string guard, long step, const std::string& detail)
      : std::runtime_error("numerical failure: guard '" + guard + "' tripped at step " +
                           std::to_string(step) + ": " + detail),
        guard_(std::move(guard)),
        step_(step) {}
  const std::string& guard() const { return guard_; }
  long step() const { return step_; }

 private:
  std::string guard_;
  long step_;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumerical = 3;

}  // namespace pcrit
