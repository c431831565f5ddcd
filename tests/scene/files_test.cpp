// Files written whole or not at all (files.hpp): the rename into place, the temporary
// removed when nothing is committed, and a target that is a device written in place (a
// rename over /dev/null would replace the device with a file: as root it once did).

#include "qmcrad/scene/files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace sc = qmcrad::scene;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Files, AWholeFileReplacesTheOldOneAndLeavesNoTemporary) {
  const std::string path = ::testing::TempDir() + "atomic.txt";
  sc::write_file_atomic(path, "old");
  sc::write_file_atomic(path, "new text");
  EXPECT_EQ(slurp(path), "new text");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  {
    sc::AtomicFile f(path);
    f.write("half of it");
  }  // not committed: the old file stays, the temporary goes
  EXPECT_EQ(slurp(path), "new text");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(Files, ADeviceIsWrittenInPlace) {
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  sc::write_file_atomic("/dev/null", "nothing");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_FALSE(fs::exists("/dev/null.tmp"));
  EXPECT_THROW(sc::write_file_atomic(::testing::TempDir(), "x"), sc::WriteError);  // a directory
}
