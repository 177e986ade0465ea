// Implements: `wingbeat keys [--markdown]`: prints the case-file keys of `kind = "flapping"`
// from the key table (src/case/CaseKeys.hpp): one key a line, or with --markdown the table of
// README.md's case-file reference, which a test compares with the README.
// Test: tests/src/test_CaseKeys.cpp
#pragma once
#include <string>

namespace CLI {
class App;
}

namespace wingbeat::cli {

/// The README table: a header row, the separator and one row per key (key, type, default,
/// range, unit, meaning), each line ending in a newline.
std::string flappingKeysMarkdown();
/// The same as plain text: key, default, range and unit, then the meaning indented below.
std::string flappingKeysText();

struct KeysOptions {
  bool markdown = false;
};
/// Adds the `keys` subcommand to `app`; returns it (true when given).
CLI::App* addKeysCommand(CLI::App& app, KeysOptions& o);
/// Prints the keys; returns the exit code (0).
int keysCommand(const KeysOptions& o);

}  // namespace wingbeat::cli
