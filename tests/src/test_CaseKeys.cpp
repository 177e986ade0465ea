// Tests: src/case/CaseKeys.hpp and src/cli/KeysCommand.hpp: README.md's case-file table of
// `kind = "flapping"` is the one `wingbeat keys --markdown` prints (so it cannot drift from the
// reader); every key of a resolved case (each hinge type, angle form and mode) has a row, so
// it has a README row too; a plain key's row drives its reading (range and required-ness) and
// its default is the FlappingCase initialiser.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <string>
#include <toml++/toml.h>
#include "src/case/CaseKeys.hpp"
#include "src/cli/KeysCommand.hpp"

using namespace wingbeat;

namespace {

/// The table lines ('|' first) of README's `kind = "flapping"` section.
std::string readmeFlappingTable() {
  std::ifstream in(std::string(WINGBEAT_SOURCE_DIR) + "/README.md");
  std::string rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("### `kind = \"flapping\"`", 0) == 0) inside = true;
    else if (inside && line.rfind("#", 0) == 0) break;
    else if (inside && line.rfind("|", 0) == 0) rows += line + "\n";
  }
  return rows;
}

FlappingCase readText(const std::string& text) {
  auto r = CaseReader::fromString("[case]\nkind = \"flapping\"\n" + text, "/tmp/case.toml");
  auto c = FlappingCase::read(r, "/tmp/case.toml");
  r.finish();
  return c;
}

void keysOf(const toml::table& t, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) keysOf(*sub, key, out);
    else out.insert(key);
  }
}

bool hasRow(const std::string& key) {
  for (const auto& k : flappingCaseKeys()) {
    if (k.key == key) return true;
    const auto star = k.key.find('*');
    if (star != std::string::npos && key.rfind(k.key.substr(0, star), 0) == 0) return true;
  }
  return false;
}

}  // namespace

TEST(CaseKeys, ReadmeTableIsTheGeneratedOne) {
  const std::string readme = readmeFlappingTable(), generated = cli::flappingKeysMarkdown();
  ASSERT_FALSE(readme.empty()) << "README.md has no ### `kind = \"flapping\"` table";
  EXPECT_EQ(readme, generated) << "README.md's flapping key table differs from the key table; replace it with the "
                                  "output of `wingbeat keys --markdown`";
}

TEST(CaseKeys, EveryResolvedKeyHasARow) {
  for (const std::string& extra :
       {std::string(""), std::string("[hinge]\ntype = \"table\"\ntheta_deg = [-10, 10]\nmoment = [1e-6, -1e-6]\n"),
        std::string("[hinge]\ntype = \"flexure\"\nyoungs_modulus = 1e9\nwidth = 1e-3\nthickness = 1e-4\nlength = 1e-3\n"),
        std::string("[hinge]\ntype = \"periodic\"\nepsilon = 0.1\n"),
        std::string("mode = \"active\"\n[kinematics]\nphi_type = \"fourier\"\nphi_cos_deg = [1.0]\n")}) {
    std::set<std::string> keys;
    keysOf(toml::parse(readText(extra).resolvedToml()), "", keys);
    for (const auto& k : keys) EXPECT_TRUE(hasRow(k)) << k << " has no row in the key table";
  }
}

TEST(CaseKeys, RowsAreUniqueAndDocumented) {
  std::set<std::string> seen;
  for (const auto& k : flappingCaseKeys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << k.key << " twice";
    EXPECT_FALSE(k.doc.empty()) << k.key;
    EXPECT_FALSE(k.type.empty()) << k.key;
    EXPECT_EQ(bool(k.read), bool(k.write)) << k.key;
  }
}

TEST(CaseKeys, PlainRowsDriveTheReader) {
  // the default is the FlappingCase initialiser
  EXPECT_EQ(flappingCaseKey("lbm.cells_per_chord").defaultText, std::to_string(FlappingCase{}.cellsPerChord));
  // the row's range refuses, naming the key
  const auto& row = flappingCaseKey("lbm.sponge_strength");
  ASSERT_TRUE(row.range.max);
  try {
    (void)readText(fmt::format("[lbm]\nsponge_strength = {}\n", *row.range.max + 1));
    FAIL() << "accepted a sponge strength above the row's maximum";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("lbm.sponge_strength"), std::string::npos) << e.what();
  }
  // a range bounded by another key follows that key's value
  EXPECT_EQ(flappingCaseKey("kinematics.ramp_periods").rangeText(), "[0, `case.periods`]");
  EXPECT_NO_THROW(readText("periods = 6\n[kinematics]\nramp_periods = 5\n"));
  EXPECT_THROW(readText("periods = 4\n[kinematics]\nramp_periods = 5\n"), CaseError);
  // a required row applies only where its condition holds
  EXPECT_THROW(readText("[hinge]\ntype = \"periodic\"\n"), CaseError);
  EXPECT_NO_THROW(readText("[hinge]\ntype = \"linear\"\n"));
}

TEST(CaseKeys, NumberText) {
  EXPECT_EQ(caseNumberText(1.5e-5), "1.5e-5");
  EXPECT_EQ(caseNumberText(2.352e-6), "2.352e-6");
  EXPECT_EQ(caseNumberText(0.1), "0.1");
  EXPECT_EQ(caseNumberText(1e13), "1e13");
  EXPECT_EQ(caseNumberText(100.0), "100");
  EXPECT_EQ(caseNumberText(20000.0), "20000");
  EXPECT_EQ(caseNumberText(-1e7), "-1e7");
  EXPECT_EQ(caseNumberText(0.00058), "0.00058");
  EXPECT_EQ(caseNumberText(1.7 * 1e-12), "1.7e-12");
  EXPECT_EQ(caseNumberText(0.0), "0");
}
