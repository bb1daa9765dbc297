#pragma once
// Output files are written whole or not at all (docs/CONTRACT.md): data goes to a
// temporary file beside the target, which commit() renames over it. A writer
// destroyed before commit() (an error, an exception) removes the temporary.

#include <filesystem>
#include <fstream>

namespace face {

// A temporary path in the target's folder that keeps the target's extension
// (video writers choose the container from it).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Renames `temporary` over `target`; throws std::runtime_error naming both on failure.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target);

class AtomicTextFile {
 public:
  explicit AtomicTextFile(std::filesystem::path target);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile&) = delete;
  AtomicTextFile& operator=(const AtomicTextFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flushes, checks for write errors, renames into place

 private:
  std::filesystem::path target_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace face
