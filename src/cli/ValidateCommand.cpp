// Implements: src/cli/ValidateCommand.hpp.
#include "src/cli/ValidateCommand.hpp"
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include "src/cli/HostThreads.hpp"

namespace wingbeat::cli {

CLI::App* addValidateCommand(CLI::App& app, ValidateCommandOptions& o) {
  auto* val = app.add_subcommand("validate", "run a verification case of VALIDATION.md");
  val->add_option("case", o.name, "case name")->required()->check(CLI::IsMember(validate::caseNames()));
  val->add_option("--json", o.jsonPath, "also write the result as JSON to this file");
  val->add_option("--collision", o.cases.collision, "collision operator")->check(CLI::IsMember({"cumulant", "bgk"}));
  val->add_option("--precision", o.cases.precision, "storage precision")->check(CLI::IsMember({"float", "double"}));
  val->add_flag("--quick", o.cases.quick, "the small version used by the test suite");
  val->add_flag("--refined", o.cases.refined, "sphere-drag: sphere inside a refined patch vs the uniform fine grid");
  val->add_option("--resolutions", o.cases.resolutions, "revolving-wing-box: cells per mean chord, e.g. 8,12,16")
      ->delimiter(',')
      ->check(CLI::Range(4, 64));
  return val;
}

int validateCommand(const ValidateCommandOptions& o, int threads) {
  KokkosSession k(threads);
  fmt::print("wingbeat validate {} ({} execution space, {} threads)\n", o.name, execSpaceName(), concurrency());
  const auto rep = validate::run(o.name, o.cases);
  fmt::print("{}", rep.text());
  if (!o.jsonPath.empty()) rep.writeJson(o.jsonPath);
  return rep.passed() ? 0 : 1;
}

}  // namespace wingbeat::cli
