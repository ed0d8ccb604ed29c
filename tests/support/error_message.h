// What a test reads of a refusal: the message of the exception of type `Error` that `attempt`
// throws, or `ifNone` when it throws none. A test that expects a refusal passes a sentence saying
// what went wrong instead (its check on the message then fails and shows it); one that checks
// that nothing was refused passes "" and compares with it.
#pragma once

#include <functional>
#include <string>

namespace sf::test {

template <class Error>
std::string messageOf(const std::function<void()>& attempt, const std::string& ifNone = "(no error)") {
  try {
    attempt();
  } catch (const Error& e) {
    return e.what();
  }
  return ifNone;
}

}  // namespace sf::test
