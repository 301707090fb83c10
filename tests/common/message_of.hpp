#pragma once
/// @file
/// What a call throws, for the tests that check the messages of errors.

#include <string>

namespace jam::test {

/// The message of the Error that call() throws; "" when it returns (another exception passes).
template <class Error, class Call>
std::string message_of(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace jam::test
