#include "vk/log.h"

#include <cstdio>

namespace vkc {

void log_line(const LogSink& sink, std::string_view line) {
  if (sink) {
    sink(line);
    return;
  }
  std::fprintf(stderr, "[vkc] %.*s\n", static_cast<int>(line.size()), line.data());
}

}  // namespace vkc
