// The malformed-input corpus (tests/cli/malformed_inputs.json): hostile and careless
// inputs for every subcommand and input format, each with the exit code and the words
// its one-line message must contain (the file, and its line or JSON path), and the rule
// that a failed run leaves no file behind. One test per case.
//
// A case: {"name", "args" (after `ocular`), "exit", "words": [...], "files": {name:
// content}, "setup": shell command}. In args and setup, {dir} is the case's scratch
// folder (the working directory), {root} the source tree, {ocular} the binary. A file's
// content is a string or a generator: {"hex": "..."}, {"repeat": s, "count": n},
// {"text": s}, each with an optional "prefix" and "then" (the next piece);
// {"gzip_zeros": n} and {"gzip_blanks": n} (gzip of n zero bytes or spaces); {"gzip_truncated_pdb": text} (its gzip cut
// in half).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const Json& corpus() {
  static const Json j = [] {
    std::ifstream in(source_dir() + "/tests/cli/malformed_inputs.json");
    return Json::parse(in);
  }();
  return j;
}

std::string substitute(std::string s, const std::string& dir) {
  const std::pair<std::string, std::string> keys[] = {
      {"{dir}", dir}, {"{root}", source_dir()}, {"{ocular}", "'" + ocular_binary() + "'"}};
  for (const auto& [k, v] : keys)
    for (size_t at = s.find(k); at != std::string::npos; at = s.find(k, at + v.size())) s.replace(at, k.size(), v);
  return s;
}

std::string gzip(const std::string& data) {
  z_stream zs{};
  deflateInit2(&zs, 9, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&zs, uLong(data.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = uInt(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = uInt(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

std::string generate(const Json& g, const std::string& dir) {
  if (g.is_string()) return substitute(g.get<std::string>(), dir);
  std::string s = g.contains("prefix") ? substitute(g["prefix"].get<std::string>(), dir) : "";
  if (g.contains("hex")) {
    const std::string h = g["hex"];
    for (size_t i = 0; i + 1 < h.size(); i += 2) s += char(std::stoi(h.substr(i, 2), nullptr, 16));
  }
  if (g.contains("text")) s += substitute(g["text"].get<std::string>(), dir);
  if (g.contains("repeat")) {
    const std::string unit = g["repeat"];
    const size_t n = g["count"];
    s.reserve(s.size() + unit.size() * n);
    for (size_t i = 0; i < n; ++i) s += unit;
  }
  if (g.contains("gzip_zeros")) s += gzip(std::string(g["gzip_zeros"].get<size_t>(), '\0'));
  if (g.contains("gzip_blanks")) s += gzip(std::string(g["gzip_blanks"].get<size_t>(), ' '));
  if (g.contains("gzip_truncated_pdb")) {
    const std::string z = gzip(g["gzip_truncated_pdb"].get<std::string>());
    s += z.substr(0, z.size() / 2);
  }
  if (g.contains("then")) s += generate(g["then"], dir);
  return s;
}

std::set<std::string> files_under(const std::string& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec))
    names.insert(fs::relative(it->path(), dir).string());
  return names;
}

class MalformedInput : public ::testing::TestWithParam<size_t> {};

TEST_P(MalformedInput, ExitCodeMessageAndNothingLeftBehind) {
  const Json& c = corpus()[GetParam()];
  const std::string name = c["name"];
  SCOPED_TRACE(name);
  const std::string dir = make_temp_dir("malformed");
  if (c.contains("files"))
    for (const auto& [file, content] : c["files"].items()) write_file(dir + "/" + file, generate(content, dir));
  if (c.contains("setup")) {
    const std::string cmd = "cd '" + dir + "' && (" + substitute(c["setup"], dir) + ") >'" + dir + "/.setup' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "setup failed: " << cmd;
    std::ifstream in(dir + "/.setup");
    const std::string said((std::istreambuf_iterator<char>(in)), {});
    if (said.find("SKIP-AS-ROOT") != std::string::npos) {
      fs::permissions(dir + "/ro", fs::perms::owner_all, fs::perm_options::add);
      fs::remove_all(dir);
      GTEST_SKIP() << "running as root: a read-only folder is writable";
    }
  }
  const std::set<std::string> before = files_under(dir);
  // `timeout`: a hang is a failure (exit 124), not a stuck suite.
  const CommandResult r = run_ocular_with_timeout(substitute(c["args"], dir), dir);
  const int expected = c["exit"];
  EXPECT_EQ(r.exit_code, expected) << "stderr: " << r.err.substr(0, 2000);
  const std::string said = r.out + r.err;
  for (const auto& w : c["words"]) {
    const std::string word = substitute(w.get<std::string>(), dir);
    EXPECT_NE(said.find(word), std::string::npos) << "missing \"" << word << "\" in: " << said.substr(0, 2000);
  }
  if (expected != 0) {
    // One line: "ocular: error: ..." (notes and warnings may come before it).
    size_t errors = 0;
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);) errors += line.rfind("ocular: error", 0) == 0 ? 1 : 0;
    EXPECT_EQ(errors, 1u) << r.err.substr(0, 2000);
    EXPECT_LE(r.err.size(), 1500u) << "a message echoes too much of its input";
  }
  for (const std::string& f : files_under(dir)) {
    if (before.count(f)) continue;
    const bool temporary = f.find(".tmp-") != std::string::npos;
    EXPECT_TRUE(expected == 0 && !temporary) << "left behind: " << f;
  }
  fs::remove_all(dir);
}

std::string case_name(const ::testing::TestParamInfo<size_t>& info) {
  std::string n = corpus()[info.param]["name"];
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::Range(size_t(0), corpus().size()), case_name);

TEST(MalformedInputCorpus, IsLargeAndCoversEverySubcommand) {
  std::set<std::string> commands;
  for (const Json& c : corpus()) {
    std::istringstream args(c["args"].get<std::string>());
    std::string first;
    args >> first;
    commands.insert(first);
  }
  EXPECT_GE(corpus().size(), 150u);
  for (const char* cmd : {"render", "info", "area", "compare", "validate"}) EXPECT_TRUE(commands.count(cmd)) << cmd;
}

}  // namespace
}  // namespace ocular::test
