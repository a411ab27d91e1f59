#pragma once
// Running mien-cli as a user runs it, for the CLI tests.
#include "tests/support/temp_dir.h"

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace mien::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

// `wrapper` goes before the program (e.g. "timeout 120 ": a hang then exits 124).
inline CliRun run(const std::string& args, const test::TempDir& dir, const std::string& wrapper = "") {
  const std::string errFile = dir.file(".stderr");
  const std::string cmd = wrapper + std::string(MIEN_CLI) + " " + args + " 2>" + errFile;
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  FILE* e = std::fopen(errFile.c_str(), "r");
  while ((n = std::fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
  std::fclose(e);
  std::filesystem::remove(errFile);
  return r;
}
inline std::string q(const std::string& s) { return "'" + s + "'"; }

}  // namespace mien::test
