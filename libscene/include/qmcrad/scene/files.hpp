#pragma once
// Files written whole or not at all: every writer of the toolkit (meshes, exports, the
// solution file, reports) goes through AtomicFile, so that a failure or a crash leaves the
// old file or none, never half of the new one.

#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace qmcrad::scene {

/// A file that could not be written; the message names it and says why.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bytes go to PATH.tmp; commit() renames it over PATH. Destroyed without commit(), the
/// temporary is removed. A PATH that is there and not a regular file (/dev/null, a FIFO,
/// /dev/stdout) is written to directly: a rename would replace the device with a file.
/// Throws WriteError.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  void write(std::string_view bytes);
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;  // tmp_ empty: written directly
  std::ofstream out_;
  bool committed_ = false;
};

/// The whole text, atomically. Throws WriteError.
void write_file_atomic(const std::string& path, std::string_view text);

}  // namespace qmcrad::scene
