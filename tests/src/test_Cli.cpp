// Tests: the `wingbeat` executable end to end — a bad case file exits with code 2 and names
// the key; `validate --json` writes the documented JSON; `bench` prints a roofline fraction.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string out;
};
Result runWingbeat(const std::string& args) {
  const char* bin = WINGBEAT_BINARY;
  const fs::path log = fs::temp_directory_path() / ("wingbeat_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = std::string(bin) + " " + args + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}
fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Cli, BadCaseFileExitsTwoWithKey) {
  const fs::path d = tempDir("wingbeat_cli_case");
  {
    std::ofstream f(d / "bad.toml");
    f << "[case]\nkind = \"taylor-green\"\n[domain]\nbox_length = 0.01\ncells = 32\n[flow]\namplitude = 0.1\n"
         "[run]\nend_time = 0.01\nsteps = 5\n";
  }
  const auto r = runWingbeat("run " + (d / "bad.toml").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("run.steps"), std::string::npos) << r.out;
  fs::remove_all(d);
}

TEST(Cli, ValidateWritesJson) {
  const fs::path d = tempDir("wingbeat_cli_json");
  // the cheapest case with an observed order (Validation.TaylorGreenQuick checks its physics)
  const auto r = runWingbeat("validate taylor-green --quick --json " + (d / "p.json").string());
  EXPECT_EQ(r.code, 0) << r.out;
  std::ifstream in(d / "p.json");
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("case"), "taylor-green");
  EXPECT_TRUE(j.at("passed").get<bool>());
  EXPECT_TRUE(j.at("wall_s").is_number());
  EXPECT_TRUE(j.at("grid").is_object());
  bool haveOrder = false;
  for (const auto& q : j.at("quantities")) {
    for (const char* k : {"name", "measured", "reference", "rel_error", "tolerance"}) EXPECT_TRUE(q.contains(k)) << k;
    haveOrder = haveOrder || q.at("name") == "order";
  }
  EXPECT_TRUE(haveOrder);
  fs::remove_all(d);
}

TEST(Cli, BenchPrintsRoofline) {
  const auto r = runWingbeat("bench --n 16 --steps 2 --stream-mib 8");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("MLUPS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("roofline"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("216 B moved"), std::string::npos) << r.out;
}

TEST(Cli, UnknownValidationCaseRejected) {
  const auto r = runWingbeat("validate no-such-case");
  EXPECT_NE(r.code, 0);
}
