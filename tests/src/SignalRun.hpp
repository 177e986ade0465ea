// Test helper: start `wingbeat --threads 1 run CASE --out OUT --quiet` as a child process, wait
// until OUT/waitFor exists (at most 20 s) and then `settle` more, send it `sig`, and return its
// exit code (negative: the signal that killed it) with its output in `log`.
#pragma once
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include "tests/src/CliRun.hpp"

namespace wingbeat::testing {

inline int runAndSignal(const std::filesystem::path& caseFile, const std::filesystem::path& out, int sig,
                        const std::string& waitFor, std::chrono::milliseconds settle, std::string& log) {
  const std::filesystem::path logFile = out.string() + ".log";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(WINGBEAT_BINARY, WINGBEAT_BINARY, "--threads", "1", "run", caseFile.c_str(), "--out", out.c_str(), "--quiet",
          (char*)nullptr);
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!std::filesystem::exists(out / waitFor) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(settle);
  ::kill(pid, sig);
  int st = 0;
  waitpid(pid, &st, 0);
  log = readAll(logFile);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
}

}  // namespace wingbeat::testing
