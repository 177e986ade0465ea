#include "src/cli/Sweep.hpp"
#include "src/cli/CpuAffinity.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include "src/case/CaseReader.hpp"
#include "output/AtomicFile.hpp"
#include "src/cli/PlotCommand.hpp"
#include "src/cli/Subprocess.hpp"
#include "src/run/CaseCheck.hpp"

namespace fs = std::filesystem;

namespace wingbeat::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string unquoted(const std::string& s) {
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    return s.substr(1, s.size() - 2);
  return s;
}

std::string safeName(const std::string& s) {
  std::string r;
  for (char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
    r += ok ? c : '_';
  }
  if (r.empty() || r == "." || r == "..") r = "_" + r;
  return r;
}

std::string lastSegment(const std::string& key) {
  const auto p = key.rfind('.');
  return p == std::string::npos ? key : key.substr(p + 1);
}

/// A value that names an existing file (relative to one of `bases`) becomes its absolute path, so
/// the case still finds it from its run directory.
bool absolutize(std::string& value, const std::vector<fs::path>& bases) {
  if (value.empty() || fs::path(value).is_absolute()) return false;
  if (value.find('/') == std::string::npos && value.find('.') == std::string::npos) return false;
  for (const auto& b : bases) {
    std::error_code ec;
    const fs::path p = b / value;
    if (fs::is_regular_file(p, ec)) {
      value = fs::weakly_canonical(fs::absolute(p)).string();
      return true;
    }
  }
  return false;
}

void absolutizeTable(toml::table& t, const std::vector<fs::path>& bases) {
  for (auto&& [k, v] : t) {
    if (auto* sub = v.as_table()) absolutizeTable(*sub, bases);
    else if (auto* s = v.as_string()) {
      std::string text = s->get();
      if (absolutize(text, bases)) *s = text;
    }
  }
}

toml::table parseCase(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", path, b.line, b.column, e.description()));
  }
}

/// Reads and removes the [sweep] table: settings and jobs (0 when absent).
std::vector<Setting> takeSweepTable(toml::table& base, const std::string& path, int& jobs) {
  std::vector<Setting> out;
  jobs = 0;
  toml::node* n = base.get("sweep");
  if (!n) return out;
  auto* t = n->as_table();
  if (!t) throw CaseError(path + ": 'sweep' must be a table ([sweep] with set = [...], jobs = N)");
  for (auto&& [k, v] : *t) {
    const std::string key(k.str());
    if (key == "set") {
      auto* a = v.as_array();
      if (!a) throw CaseError(path + ": key 'sweep.set' must be an array of strings \"key=v1,v2,...\"");
      for (auto&& e : *a) {
        auto s = e.value<std::string>();
        if (!s) throw CaseError(path + ": key 'sweep.set' must be an array of strings \"key=v1,v2,...\"");
        try {
          out.push_back(parseSetting(*s));
        } catch (const std::invalid_argument& ex) {
          throw CaseError(path + ": key 'sweep.set': " + ex.what());
        }
      }
    } else if (key == "jobs") {
      auto j = v.value_exact<int64_t>();
      if (!j || *j < 1 || *j > 1024) throw CaseError(path + ": key 'sweep.jobs' must be an integer in [1, 1024]");
      jobs = int(*j);
    } else {
      throw CaseError(path + ": unknown key 'sweep." + key + "' (allowed: set, jobs)");
    }
  }
  base.erase("sweep");
  return out;
}

double number(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return (it != j.end() && it->is_number()) ? it->get<double>() : kNaN;
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string("nan"); }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) r += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return r + "\"";
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& p, const std::string& text) { output::writeFileAtomically(p.string(), text); }

/// The error of a failed run from its log: from the last line that mentions "error" (at most 3
/// lines), else the last non-empty line; empty if none.
std::string logError(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line.substr(0, 300));
  if (lines.empty()) return {};
  std::size_t from = lines.size() - 1;
  for (std::size_t k = lines.size(); k-- > 0;)
    if (lines[k].find("error") != std::string::npos) {
      from = k;
      break;
    }
  std::string out;
  for (std::size_t k = from; k < lines.size() && k < from + 3; ++k) out += (out.empty() ? "" : "\n      ") + lines[k];
  return out;
}

/// The case check of one generated case; its refusal names the case and its overrides.
void checkSweepCase(const SweepOptions& opt, const SweepCase& c, const std::string& text, const fs::path& outDir) {
  try {
    opt.checkCase(text, (fs::absolute(outDir) / c.dirName / "case.toml").string());
  } catch (const CaseError& e) {
    std::string set;
    for (const auto& [k, v] : c.values) set += (set.empty() ? "" : ", ") + k + "=" + unquoted(v);
    throw CaseError(fmt::format("sweep case {} ({}) is refused, nothing was run:\n{}", c.dirName, set, e.what()));
  }
}


/// The generated case file of every case: the base with the case's overrides, under a header
/// naming them (file values made absolute against `bases`).
std::vector<std::string> caseTexts(const std::string& casePath, const toml::table& base,
                                   const std::vector<SweepCase>& cases, const std::vector<fs::path>& bases) {
  std::vector<std::string> texts;
  for (const auto& c : cases) {
    toml::table t = base;
    std::string header = "# generated by wingbeat sweep from " + fs::absolute(casePath).string() + ":";
    for (const auto& [k, v] : c.values) {
      std::string value = unquoted(v);
      const bool isPath = absolutize(value, bases);
      assignAtPath(t, k, isPath ? "\"" + value + "\"" : v);
      header += " " + k + "=" + unquoted(v);
    }
    texts.push_back(header + "\n" + toTomlText(t, &base));
  }
  return texts;
}

/// The cycle quantities of one summary.json into `row`; false when it cannot be read.
bool readSummary(const fs::path& p, SweepRow& row) {
  try {
    std::ifstream in(p);
    const auto j = nlohmann::json::parse(in);
    row.meanLift_uN = number(j, "mean_lift_uN");
    row.thetaMax_deg = number(j, "theta_max_deg");
    row.thetaMin_deg = number(j, "theta_min_deg");
    row.meanPower_mW = number(j, "mean_power_mW");
    row.thetaPhase_deg = number(j, "theta_phase_deg");
    row.copYHat = number(j, "cop_y_hat");
    row.copZHat = number(j, "cop_z_hat");
    row.copYHatLoaded = number(j, "cop_y_hat_loaded");
    row.copZHatLoaded = number(j, "cop_z_hat_loaded");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

/// One member through the runner, its row's status and its progress line.
void runOneCase(const fs::path& dir, const CaseRunner& runner, SweepRow& row, std::size_t& done, std::size_t total,
                std::mutex& logMutex, std::ostream& log) {
  const auto t0 = std::chrono::steady_clock::now();
  int rc;
  try {
    rc = runner(dir / "case.toml", dir);
  } catch (const std::exception& e) {
    rc = kSpawnFailed;
    std::lock_guard<std::mutex> g(logMutex);
    log << fmt::format("  {}: runner error: {}\n", row.c.dirName, e.what());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool ok = rc == 0 && runFinished(dir);
  row.exitCode = rc;
  row.status = ok ? "finished" : "failed";
  std::lock_guard<std::mutex> g(logMutex);
  ++done;
  if (ok) {
    log << fmt::format("  [{}/{}] {}: finished ({:.1f} s)\n", done, total, row.c.dirName, wall);
  } else {
    log << fmt::format("  [{}/{}] {}: FAILED (exit code {}{}), see {}\n", done, total, row.c.dirName, rc,
                       rc == 0 ? ", no finished summary.json" : "", (dir / "run.log").string());
    const std::string last = logError(dir / "run.log");
    if (!last.empty()) log << "      " << last << "\n";
  }
  log.flush();
}

/// The members `todo` through the runner, plan.jobs at a time (each job's children on their own
/// share of the cores).
void runCases(const SweepPlan& plan, const std::vector<std::size_t>& todo, const CaseRunner& runner,
              SweepResult& res, std::ostream& log) {
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;  // guarded by logMutex
  std::mutex logMutex;
  auto worker = [&]() {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      const std::size_t i = todo[k];
      runOneCase(plan.outDir / plan.cases[i].dirName, runner, res.rows[i], done, todo.size(), logMutex, log);
    }
  };
  const int nThreads = std::min<int>(plan.jobs, int(todo.size()));
  if (nThreads <= 1) return worker();
  std::vector<std::thread> pool;
  for (int t = 0; t < nThreads; ++t)
    pool.emplace_back([&worker, t, nThreads] {
      setJobSlot(t, nThreads);
      worker();
    });
  for (auto& t : pool) t.join();
}

}  // namespace

int effectiveJobs(const SweepOptions& opt) {
  if (opt.jobs > 0) return opt.jobs;
  toml::table base = parseCase(opt.casePath);
  int tableJobs = 0;
  (void)takeSweepTable(base, opt.casePath, tableJobs);
  return std::max(1, tableJobs);
}

std::vector<Setting> mergeSettings(const std::vector<Setting>& fromTable, const std::vector<Setting>& fromCli) {
  for (const auto* list : {&fromTable, &fromCli})
    for (std::size_t i = 0; i < list->size(); ++i)
      for (std::size_t j = i + 1; j < list->size(); ++j)
        if ((*list)[i].key == (*list)[j].key)
          throw std::invalid_argument("key '" + (*list)[i].key + "' is set twice in the sweep" +
                                      (list == &fromCli ? " (--set)" : " ([sweep] set)"));
  std::vector<Setting> out = fromTable;
  for (const auto& s : fromCli) {
    auto it = std::find_if(out.begin(), out.end(), [&](const Setting& o) { return o.key == s.key; });
    if (it != out.end()) *it = s;
    else out.push_back(s);
  }
  return out;
}

std::vector<SweepCase> cartesianProduct(const std::vector<Setting>& settings) {
  std::vector<SweepCase> cases;
  if (settings.empty()) return cases;
  std::vector<std::size_t> idx(settings.size(), 0);
  while (true) {
    SweepCase c;
    for (std::size_t k = 0; k < settings.size(); ++k) c.values.emplace_back(settings[k].key, settings[k].values[idx[k]]);
    cases.push_back(std::move(c));
    // odometer: the last setting turns fastest
    std::size_t k = settings.size();
    while (k > 0) {
      --k;
      if (++idx[k] < settings[k].values.size()) break;
      idx[k] = 0;
      if (k == 0) {
        caseDirNames(cases);
        return cases;
      }
    }
  }
}

void caseDirNames(std::vector<SweepCase>& cases) {
  if (cases.empty()) return;
  std::map<std::string, int> segCount;
  for (const auto& [k, v] : cases.front().values) ++segCount[lastSegment(k)];
  std::map<std::string, int> used;
  for (auto& c : cases) {
    std::string name;
    for (const auto& [k, v] : c.values) {
      const std::string label = segCount[lastSegment(k)] > 1 ? k : lastSegment(k);
      std::string val = unquoted(v);
      // a path names the case by its stem ("geometry/wing.csv" -> "wing"); numbers stay as written
      if (val.find('/') != std::string::npos ||
          (inferKind(val) == ValueKind::String && fs::path(val).has_extension() && !fs::path(val).stem().empty()))
        val = fs::path(val).stem().string();
      if (!name.empty()) name += "__";
      std::string l = label;
      std::replace(l.begin(), l.end(), '.', '-');
      name += safeName(l) + "=" + safeName(val);
    }
    const int n = ++used[name];
    c.dirName = n == 1 ? name : fmt::format("{}_{}", name, n);
  }
}

std::vector<std::string> runnerArguments(const std::string& exe, int threads, const fs::path& caseToml,
                                         const fs::path& runDir) {
  std::vector<std::string> a{exe};
  if (threads > 0) a.insert(a.end(), {"--threads", std::to_string(threads)});
  a.insert(a.end(), {"run", caseToml.string(), "--out", runDir.string(), "--quiet"});
  return a;
}

CaseRunner subprocessRunner(const std::string& exe, int threads) {
  return [exe, threads](const fs::path& caseToml, const fs::path& runDir) {
    return runProcess(runnerArguments(exe, threads, caseToml, runDir), (runDir / "run.log").string());
  };
}

bool runFinished(const fs::path& runDir) {
  const fs::path p = runDir / "summary.json";
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  try {
    std::ifstream in(p);
    const auto j = nlohmann::json::parse(in);
    return j.is_object() && j.value("status", std::string()) == "finished";
  } catch (const std::exception&) {
    return false;
  }
}

std::string sweepCsv(const SweepResult& r) {
  std::string s;
  for (const auto& k : r.keys) s += csvField(k) + ",";
  s += "mean_lift_uN,theta_max_deg,theta_min_deg,mean_power_mW,theta_phase_deg,cop_y_hat,cop_z_hat,"
       "cop_y_hat_loaded,cop_z_hat_loaded,status,dir\n";
  for (const auto& row : r.rows) {
    for (const auto& [k, v] : row.c.values) s += csvField(unquoted(v)) + ",";
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", num(row.meanLift_uN), num(row.thetaMax_deg),
                     num(row.thetaMin_deg), num(row.meanPower_mW), num(row.thetaPhase_deg), num(row.copYHat),
                     num(row.copZHat), num(row.copYHatLoaded), num(row.copZHatLoaded), row.status,
                     csvField(row.c.dirName));
  }
  return s;
}

SweepPlan planSweep(const SweepOptions& opt) {
  toml::table base = parseCase(opt.casePath);
  int tableJobs = 0;
  const auto tableSettings = takeSweepTable(base, opt.casePath, tableJobs);
  std::vector<Setting> cli;
  for (const auto& s : opt.set) cli.push_back(parseSetting(s));
  SweepPlan plan;
  plan.settings = mergeSettings(tableSettings, cli);
  if (plan.settings.empty())
    throw std::invalid_argument("nothing to sweep: give --set key=v1,v2,... or a [sweep] table with set = [...]");
  plan.jobs = std::max(1, opt.jobs > 0 ? opt.jobs : (tableJobs > 0 ? tableJobs : 1));

  const fs::path caseDir = fs::absolute(opt.casePath).parent_path();
  absolutizeTable(base, {caseDir});
  std::string caseName = fs::path(opt.casePath).stem().string();
  if (auto n = base.at_path("case.name").value<std::string>()) caseName = *n;
  plan.caseName = safeName(caseName);
  plan.outDir = opt.outDir.empty() ? fs::path("sweep_" + plan.caseName) : fs::path(opt.outDir);
  plan.cases = cartesianProduct(plan.settings);
  for (const auto& s : plan.settings)
    if (!base.at_path(s.key)) plan.keysNotInBase.push_back(s.key);

  // Build every case file first, so a bad value stops the sweep before anything runs.
  plan.texts = caseTexts(opt.casePath, base, plan.cases, {caseDir, fs::current_path()});
  if (opt.checkCase)
    for (std::size_t i = 0; i < plan.cases.size(); ++i) checkSweepCase(opt, plan.cases[i], plan.texts[i], plan.outDir);
  return plan;
}

SweepResult emptyResult(const SweepPlan& plan) {
  SweepResult res;
  res.outDir = plan.outDir;
  res.csvPath = plan.outDir / "sweep.csv";
  for (const auto& s : plan.settings) res.keys.push_back(s.key);
  res.rows.resize(plan.cases.size());
  for (std::size_t i = 0; i < plan.cases.size(); ++i) res.rows[i].c = plan.cases[i];
  return res;
}

bool memberUpToDate(const fs::path& dir, const std::string& text) {
  const fs::path inputCopy = dir / "sweep_input.toml";
  return runFinished(dir) && (!fs::exists(inputCopy) || readText(inputCopy) == text);
}

std::vector<std::size_t> prepareCaseDirs(const SweepPlan& plan, SweepResult& res, std::ostream& log) {
  fs::create_directories(plan.outDir);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    auto& row = res.rows[i];
    const fs::path dir = plan.outDir / plan.cases[i].dirName;
    if (memberUpToDate(dir, plan.texts[i])) {
      row.skipped = true;
      row.status = "finished";
      log << fmt::format("  {}: finished before, skipped\n", plan.cases[i].dirName);
      continue;
    }
    if (fs::exists(dir)) {
      log << fmt::format("  {}: {}, rerun from scratch\n", plan.cases[i].dirName,
                         runFinished(dir) ? "inputs changed" : "incomplete");
      fs::remove_all(dir);
    }
    fs::create_directories(dir);
    writeText(dir / "case.toml", plan.texts[i]);
    writeText(dir / "sweep_input.toml", plan.texts[i]);
    todo.push_back(i);
  }
  return todo;
}

void tabulate(SweepResult& res) {
  res.ran = res.skipped = res.failed = res.missing = 0;
  for (auto& row : res.rows) {
    row.meanLift_uN = row.thetaMax_deg = row.thetaMin_deg = row.meanPower_mW = row.thetaPhase_deg = kNaN;
    row.copYHat = row.copZHat = row.copYHatLoaded = row.copZHatLoaded = kNaN;
    if (row.status == "finished" && !readSummary(res.outDir / row.c.dirName / "summary.json", row))
      row.status = "failed";
    if (row.status == "failed") ++res.failed;
    else if (row.status == "missing") ++res.missing;
    else if (row.skipped) ++res.skipped;
    else ++res.ran;
  }
  writeText(res.csvPath, sweepCsv(res));
}

SweepResult runSweep(const SweepOptions& opt, const CaseRunner& runner, std::ostream& log) {
  const SweepPlan plan = planSweep(opt);
  SweepResult res = emptyResult(plan);
  fs::create_directories(plan.outDir);
  log << fmt::format("wingbeat sweep {}: {} cases into {} ({} at a time)\n", opt.casePath, plan.cases.size(),
                     plan.outDir.string(), plan.jobs);
  for (const auto& k : plan.keysNotInBase)
    log << fmt::format("  note: '{}' is not in the base case; it is added (type from its text) and the case "
                       "reader decides whether it is a known key\n", k);
  const auto todo = prepareCaseDirs(plan, res, log);
  log.flush();  // before children write to the same terminal
  runCases(plan, todo, runner, res, log);
  tabulate(res);
  return res;
}

int sweepCommand(const SweepOptions& opt, int threads, bool plot) {
  // Children share the cores: without --threads or OMP_NUM_THREADS, split them over the jobs.
  const int jobs = effectiveJobs(opt);
  if (threads <= 0 && !std::getenv("OMP_NUM_THREADS") && jobs > 1)
    threads = std::max(1, int(std::thread::hardware_concurrency()) / jobs);
  const std::string exe = selfExecutable();
  if (exe.empty()) throw std::runtime_error("cannot find this executable (/proc/self/exe) to run the cases");
  SweepOptions checked = opt;
  checked.checkCase = [threads](const std::string& text, const std::string& path) {
    checkCaseText(text, path, std::max(1, threads));
  };
  const auto r = runSweep(checked, subprocessRunner(exe, threads), std::cout);

  std::cout << fmt::format("\n{}  ({} run, {} skipped, {} failed)\n", r.csvPath.string(), r.ran, r.skipped, r.failed);
  std::cout << sweepCsv(r);
  int rc = r.failed > 0 ? 1 : 0;
  std::cout.flush();
  if (plot) {
    const int prc = plotSweep(r.outDir.string());
    if (prc != 0) {
      std::cerr << "error: the sweep plots failed (sweep.csv is complete; --no-plot skips the plots)\n";
      rc = rc ? rc : prc;
    }
  }
  if (r.failed > 0) std::cerr << fmt::format("error: {} of {} cases failed\n", r.failed, r.rows.size());
  return rc;
}

}  // namespace wingbeat::cli
