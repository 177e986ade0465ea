// Implements: the one table of the `kind = "flapping"` case-file keys: dotted key, type,
// default, allowed range, SI unit and a one-line meaning. The README's case-file table is
// printed from it (`wingbeat keys --markdown`, src/cli/KeysCommand.hpp), and for the plain keys
// (one number, integer, bool, number array or choice, bound to one FlappingCase member whose
// initialiser is the default) it drives FlappingCase::read and resolvedToml(). The other rows
// only document keys that FlappingCase::read handles by hand (see there).
// Test: tests/src/test_CaseKeys.cpp
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>
#include <toml++/toml.h>
#include "src/case/CaseReader.hpp"
#include "src/case/FlappingCase.hpp"

namespace wingbeat {

struct CaseKey {
  std::string key;          ///< dotted: section.leaf
  std::string type;         ///< as the README shows it ("number", "integer", `"a"`/`"b"`, ...)
  std::string defaultText;  ///< the default as the README shows it ("required" when there is none)
  CaseRange range;          ///< allowed interval of the value (of each element of an array)
  std::string upTo;         ///< key whose value is the range's maximum ("" = range.max applies)
  std::string unit;         ///< SI unit of the value ("" = none)
  std::string doc;          ///< one line: what the key sets
  bool required = false;    ///< no default: the key must be given (where it applies)
  /// Null: always read and written; otherwise only for cases where it returns true.
  bool (*applies)(const FlappingCase&) = nullptr;
  int FlappingCase::*upToMember = nullptr;  ///< the member holding the value of `upTo`
  /// Plain keys: read the key into the case / write it into the resolved case's section table.
  /// Empty for the rows that FlappingCase::read and resolvedToml() handle by hand.
  std::function<void(const CaseKey&, CaseReader&, FlappingCase&)> read;
  std::function<void(const CaseKey&, const FlappingCase&, toml::table&)> write;

  std::string section() const { return key.substr(0, key.find('.')); }
  std::string leaf() const { return key.substr(key.find('.') + 1); }
  /// The range as the README shows it ("[1, 1000]", "(0, 0.2]", "≥ 0", "[0, `case.periods`]").
  std::string rangeText() const;
  /// The range for a case being read: range.max replaced by the value of `upTo`.
  CaseRange rangeFor(const FlappingCase& c) const;
};

/// Every key of `kind = "flapping"`, in the order of the case-file reference.
const std::vector<CaseKey>& flappingCaseKeys();
/// The row of one key; throws std::out_of_range for a key the table lacks.
const CaseKey& flappingCaseKey(std::string_view key);

/// Reads the plain keys of one section that apply to `c`, in table order.
void readPlainKeys(CaseReader& r, FlappingCase& c, std::string_view section);
/// Writes every plain key that applies to `c` into its section table of `root`.
void writePlainKeys(const FlappingCase& c, toml::table& root);

/// A number as the key table shows it: 10 significant digits, fixed from 1e-4 to 1e5, else
/// scientific without padding (1.5e-5, 1e7).
std::string caseNumberText(double v);

}  // namespace wingbeat
