#include "io/atomic_file.h"

#include <atomic>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace face {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  static std::atomic<int> counter{0};
  // Built by appending: GCC 12 flags a false -Wrestrict on "." + std::string.
  std::string name(".");
  name.append(target.stem().string()).append(".tmp-").append(std::to_string(::getpid()));
  name.append("-").append(std::to_string(counter++)).append(target.extension().string());
  return target.parent_path() / name;
}

void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot move the finished output into place at '" + target.string() + "'");
  }
}

AtomicTextFile::AtomicTextFile(std::filesystem::path target)
    : target_(std::move(target)), temporary_(temporary_path_for(target_)), out_(temporary_) {
  if (!out_) throw std::runtime_error("cannot write '" + target_.string() + "' (is the folder there and writable?)");
}

AtomicTextFile::~AtomicTextFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;  // best effort: we are already unwinding from an error
  std::filesystem::remove(temporary_, ignored);
}

void AtomicTextFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("writing '" + target_.string() + "' failed (disk full?)");
  out_.close();
  commit_temporary(temporary_, target_);
  committed_ = true;
}

}  // namespace face
