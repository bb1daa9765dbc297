#pragma once
// Where ccatrack's JSON lines go: "-" is standard output, a line flushed per
// frame (for a live pipeline's consumer); a path is written to a temporary
// file beside it and renamed into place at the end of the stream (whole or
// not at all, as every output of the project), removed when the stream ends
// in an error instead.

#include <cstdio>
#include <filesystem>
#include <string>

namespace ccagst {

class JsonLinesFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be written.
  explicit JsonLinesFile(const std::string& location);
  ~JsonLinesFile();  // without commit(): the temporary file is removed
  JsonLinesFile(const JsonLinesFile&) = delete;
  JsonLinesFile& operator=(const JsonLinesFile&) = delete;

  void write(const std::string& lines);
  void commit();  // throws std::runtime_error when the data did not all reach the disk

 private:
  std::filesystem::path target_, temporary_;
  std::FILE* file_ = nullptr;
  bool to_stdout_ = false;
};

}  // namespace ccagst
