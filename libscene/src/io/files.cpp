#include "qmcrad/scene/files.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace qmcrad::scene {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  std::error_code ec;
  const auto status = std::filesystem::status(path_, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) throw WriteError(path_ + ": cannot write: it is a directory");
    tmp_.clear();  // a device or a FIFO: written in place
    out_.open(path_, std::ios::binary);
    if (!out_) throw WriteError(path_ + ": cannot write");
    return;
  }
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw WriteError(path_ + ": cannot write (" + tmp_ + " cannot be created)");
}

AtomicFile::~AtomicFile() {
  if (committed_ || tmp_.empty()) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void AtomicFile::write(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw WriteError(path_ + ": cannot write");
}

void AtomicFile::commit() {
  out_.close();
  if (!out_) throw WriteError(path_ + ": cannot write");
  committed_ = tmp_.empty();
  if (committed_) return;
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw WriteError(path_ + ": cannot move the written file into place: " + ec.message());
  committed_ = true;
}

void write_file_atomic(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

}  // namespace qmcrad::scene
