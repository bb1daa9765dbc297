// Where the runtime reports its choices (device, queue family, quirks).
#pragma once

#include <functional>
#include <string_view>

namespace vkc {

// Receives one line at a time, without a trailing newline. An empty sink
// means "write to stderr with a [vkc] prefix".
using LogSink = std::function<void(std::string_view line)>;

void log_line(const LogSink& sink, std::string_view line);

}  // namespace vkc
