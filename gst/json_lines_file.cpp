#include "json_lines_file.h"

#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace ccagst {

JsonLinesFile::JsonLinesFile(const std::string& location) : target_(location), to_stdout_(location == "-") {
  if (to_stdout_) {
    file_ = stdout;
    return;
  }
  temporary_ = target_.parent_path() / ("." + target_.filename().string() + ".tmp-" + std::to_string(::getpid()));
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write '" + location + "' (is the folder there and writable?)");
}

JsonLinesFile::~JsonLinesFile() {
  if (to_stdout_ || !file_) return;
  std::fclose(file_);
  std::error_code ignored;  // the stream failed or stopped early: nothing half-written stays
  std::filesystem::remove(temporary_, ignored);
}

void JsonLinesFile::write(const std::string& lines) {
  if (std::fwrite(lines.data(), 1, lines.size(), file_) != lines.size())
    throw std::runtime_error("writing '" + target_.string() + "' failed (disk full?)");
  if (to_stdout_) std::fflush(file_);
}

void JsonLinesFile::commit() {
  if (to_stdout_) return;
  const bool written = std::fflush(file_) == 0 && !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code error;
  if (!written || !closed) {
    std::filesystem::remove(temporary_, error);
    throw std::runtime_error("writing '" + target_.string() + "' failed (disk full?)");
  }
  std::filesystem::rename(temporary_, target_, error);
  if (error) {
    std::filesystem::remove(temporary_, error);
    throw std::runtime_error("cannot move the finished '" + target_.string() + "' into place");
  }
}

}  // namespace ccagst
