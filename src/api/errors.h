#pragma once
// The public API's one exception type at its boundary: whatever the layers
// below throw (std::runtime_error, std::invalid_argument, vkc::Error) comes
// out as cca_tracker::Error with the same message. Out of memory stays
// std::bad_alloc.

#include "cca_tracker/types.h"

#include <exception>
#include <new>

namespace cca_tracker::detail {

template <typename Body>
decltype(auto) translate_errors(Body&& body) {
  try {
    return body();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

}  // namespace cca_tracker::detail
