// Tests: src/case/CaseChoices.hpp: every choice name reads back as its enum value, names are
// distinct, and an unknown name is refused with the file, key, value and the allowed names.
#include <gtest/gtest.h>
#include <set>
#include "src/case/CaseChoices.hpp"

using namespace wingbeat;

namespace {

template <class E>
void expectRoundTrip() {
  std::set<std::string> seen;
  for (E e : CaseChoice<E>::values) {
    const std::string n = caseName(e);
    EXPECT_TRUE(seen.insert(n).second) << "name '" << n << "' used twice";
    auto r = CaseReader::fromString("[s]\nk = \"" + n + "\"\n", "c.toml");
    EXPECT_EQ(readChoice<E>(r, "s.k", std::nullopt), e) << n;
  }
}

}  // namespace

TEST(CaseChoices, NamesReadBackAsTheirValue) {
  expectRoundTrip<Backend>();
  expectRoundTrip<coupling::PitchMode>();
  expectRoundTrip<coupling::PitchScheme>();
  expectRoundTrip<HingeType>();
  expectRoundTrip<AngleForm>();
  expectRoundTrip<coupling::AngleUnit>();
  expectRoundTrip<CsvSmoothing>();
  expectRoundTrip<kernels::refinement::InterfaceScheme>();
  expectRoundTrip<kernels::CollisionKind>();
  expectRoundTrip<Precision>();
  expectRoundTrip<coupling::TranslationalForceModel>();
  expectRoundTrip<coupling::NormalCoefficientForm>();
}

TEST(CaseChoices, DefaultWhenAbsent) {
  auto r = CaseReader::fromString("[s]\n", "c.toml");
  EXPECT_EQ(readChoice<HingeType>(r, "s.k", HingeType::Table), HingeType::Table);
  EXPECT_THROW(readChoice<HingeType>(r, "s.k", std::nullopt), CaseError);
}

TEST(CaseChoices, UnknownNameIsRefusedWithTheAllowedNames) {
  auto r = CaseReader::fromString("[hinge]\ntype = \"spring\"\n", "c.toml");
  try {
    (void)readChoice<HingeType>(r, "hinge.type", HingeType::Linear);
    FAIL() << "accepted 'spring'";
  } catch (const CaseError& e) {
    EXPECT_STREQ(e.what(), "c.toml:2: key 'hinge.type': 'spring' is not one of: linear, flexure, table, periodic");
  }
}
