#pragma once
// For tests of bad input: the InputError an action throws, to check its file, line, field and
// message (a test failure, and an empty error, when it throws none).
#include <functional>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace hydrobem::test {

inline InputError input_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError was thrown";
  return InputError("", 0, "", "");
}

}  // namespace hydrobem::test
