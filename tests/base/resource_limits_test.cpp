// Limits checked before memory is spent (common/base/resource_limits.h) and bounded input
// reading (common/base/input_file.h).
#include "common/base/resource_limits.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <filesystem>
#include <string>

#include "common/base/error.h"
#include "common/base/input_file.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Restores the process-wide limits a test changes.
struct LimitsGuard {
  ResourceLimits saved = resource_limits();
  ~LimitsGuard() {
    set_max_memory_bytes(saved.max_memory_bytes);
    set_max_input_bytes(saved.max_input_bytes);
  }
};

TEST(ResourceLimits, ByteSizesParseWithBinarySuffixes) {
  EXPECT_EQ(parse_byte_size("100", "--x"), 100u);
  EXPECT_EQ(parse_byte_size("8G", "--x"), uint64_t(8) << 30);
  EXPECT_EQ(parse_byte_size("512M", "--x"), uint64_t(512) << 20);
  EXPECT_EQ(parse_byte_size("1.5K", "--x"), 1536u);
  EXPECT_EQ(parse_byte_size("2T", "--x"), uint64_t(2) << 40);
  for (const char* bad : {"", "0", "-1G", "8Q", "lots", "nan", "inf", "1e300G", "G"})
    EXPECT_NE(message_of([&] { parse_byte_size(bad, "--max-memory"); }).find("--max-memory"), std::string::npos)
        << bad;
}

TEST(ResourceLimits, DefaultMemoryLimitIsAFractionOfPhysicalMemory) {
  const uint64_t phys = physical_memory_bytes();
  ASSERT_GT(phys, 0u);
  LimitsGuard guard;
  EXPECT_LE(resource_limits().max_memory_bytes, phys);
  EXPECT_GE(resource_limits().max_memory_bytes, phys / 2);
}

TEST(ResourceLimits, CheckMemoryRefusesAboveTheLimitAndNaN) {
  LimitsGuard guard;
  set_max_memory_bytes(uint64_t(1) << 30);
  EXPECT_NO_THROW(check_memory(double(uint64_t(1) << 30), "x"));
  const std::string m = message_of([] { check_memory(31e9, "a 16384x16384 image"); });
  EXPECT_NE(m.find("a 16384x16384 image: would need about 28.9 GiB"), std::string::npos) << m;
  EXPECT_NE(m.find("limit of 1 GiB (--max-memory)"), std::string::npos) << m;
  EXPECT_NE(message_of([] { check_memory(std::nan(""), "x"); }), "");
  EXPECT_NE(message_of([] { check_memory(HUGE_VAL, "x"); }), "");
}

TEST(InputFile, RefusesFoldersMissingFilesAndOversizedFiles) {
  const std::string dir = test::make_temp_dir("input_file");
  EXPECT_NE(message_of([&] { read_input_file(dir, "scene file", InputKind::Text); }).find("is a folder"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_input_file(dir + "/none", "scene file", InputKind::Text); }).find("no such file"),
            std::string::npos);
  test::write_file(dir + "/big.json", std::string(5000, ' '));
  LimitsGuard guard;
  set_max_input_bytes(4096);
  const std::string m = message_of([&] { read_input_file(dir + "/big.json", "scene file", InputKind::Text); });
  EXPECT_NE(m.find("big.json: larger than the input limit of 4 KiB"), std::string::npos) << m;
  set_max_input_bytes(5000);
  EXPECT_EQ(read_input_file(dir + "/big.json", "scene file", InputKind::Text).size(), 5000u);
  std::filesystem::remove_all(dir);
}

TEST(InputFile, TextWithANulByteIsRefusedAtTheFirstBlock) {
  // /dev/zero never ends: only the first block's NUL check stops it (before: read until
  // memory ran out).
  const std::string m = message_of([] { read_input_file("/dev/zero", "structure file", InputKind::TextOrGzip); });
  EXPECT_NE(m.find("/dev/zero: binary data (a NUL byte at offset 0)"), std::string::npos) << m;
  const std::string dir = test::make_temp_dir("input_file_nul");
  test::write_file(dir + "/x.json", std::string("{\"a\": 1}\n") + '\0');
  const std::string n = message_of([&] { read_input_file(dir + "/x.json", "scene file", InputKind::Text); });
  EXPECT_NE(n.find("NUL byte at offset 9"), std::string::npos) << n;
  EXPECT_EQ(read_input_file(dir + "/x.json", "blob", InputKind::Binary).size(), 10u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ocular
