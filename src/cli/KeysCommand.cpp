// Implements: src/cli/KeysCommand.hpp.
#include "src/cli/KeysCommand.hpp"
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include "src/case/CaseKeys.hpp"

namespace wingbeat::cli {

std::string flappingKeysMarkdown() {
  std::string s = "| key | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : flappingCaseKeys())
    s += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.key, k.type, k.defaultText, k.rangeText(), k.unit,
                     k.doc);
  return s;
}

std::string flappingKeysText() {
  std::string s;
  for (const auto& k : flappingCaseKeys()) {
    s += fmt::format("{:<42} default {}", k.key, k.defaultText);
    if (!k.rangeText().empty()) s += ", range " + k.rangeText();
    if (!k.unit.empty()) s += " [" + k.unit + "]";
    s += fmt::format("\n    {}: {}\n", k.type, k.doc);
  }
  return s;
}

CLI::App* addKeysCommand(CLI::App& app, KeysOptions& o) {
  auto* c = app.add_subcommand("keys", "list the case-file keys of kind = \"flapping\" (type, default, range, unit)");
  c->add_flag("--markdown", o.markdown, "print the README's case-file table");
  return c;
}

int keysCommand(const KeysOptions& o) {
  fmt::print("{}", o.markdown ? flappingKeysMarkdown() : flappingKeysText());
  return 0;
}

}  // namespace wingbeat::cli
