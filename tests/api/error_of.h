#pragma once
// What a call into the public API says when it refuses: the message of the
// cca_tracker::Error it throws, for tests that check which field is named.
#include "cca_tracker/cca_tracker.h"

#include <functional>
#include <string>

namespace cca_tracker::testing {

inline std::string error_of(const std::function<void()>& body) {
  try {
    body();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no cca_tracker::Error)";
}

}  // namespace cca_tracker::testing
