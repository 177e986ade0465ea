// Implements: `wingbeat validate CASE [--json FILE] [--collision C] [--precision P] [--quick]
// [--refined]`: runs one verification case of VALIDATION.md (src/validate/Cases.hpp), prints
// its report and optionally writes it as JSON.
#pragma once
#include <string>
#include "src/validate/Cases.hpp"

namespace CLI {
class App;
}

namespace wingbeat::cli {

struct ValidateCommandOptions {
  std::string name, jsonPath;
  validate::Options cases;
};
/// Adds the `validate` subcommand to `app`; returns it (true when given).
CLI::App* addValidateCommand(CLI::App& app, ValidateCommandOptions& o);
/// Runs the case with `threads` host threads (-1: default); returns 0 passed, 1 out of tolerance.
int validateCommand(const ValidateCommandOptions& o, int threads);

}  // namespace wingbeat::cli
