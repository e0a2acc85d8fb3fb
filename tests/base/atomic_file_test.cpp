// AtomicFile: the temporary exists from construction (an unwritable output fails before
// any work), is removed unless committed, and is registered for removal on a signal.
#include "common/base/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/base/error.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

namespace fs = std::filesystem;

size_t entries(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().empty() ? 0 : 1;
  return n;
}

TEST(AtomicFile, CreatesItsTemporaryAtOnceAndRemovesItUnlessCommitted) {
  const std::string dir = test::make_temp_dir("atomic");
  {
    AtomicFile f(dir + "/out.exr");
    EXPECT_TRUE(fs::exists(f.temp_path()));
    EXPECT_EQ(fs::path(f.temp_path()).extension(), ".exr");
  }
  EXPECT_EQ(entries(dir), 0u);
  {
    AtomicFile f(dir + "/out.txt");
    test::write_file(f.temp_path(), "x");
    f.commit();
  }
  EXPECT_TRUE(fs::exists(dir + "/out.txt"));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableTargetsAreTheUsersInputErrors) {
  const std::string dir = test::make_temp_dir("atomic_bad");
  fs::create_directory(dir + "/d.exr");
  EXPECT_THROW(AtomicFile(dir + "/d.exr"), InputError);
  EXPECT_THROW(AtomicFile(dir + "/missing/x.exr"), InputError);
  EXPECT_THROW(AtomicFile("/proc/ocular-x.exr"), InputError);
  EXPECT_EQ(entries(dir), 1u);  // only d.exr
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ocular
