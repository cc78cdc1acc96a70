#pragma once
// Runs the pcrit binary with arguments, capturing exit code and combined output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

namespace pcrit::test {

struct CliResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// `prefix` goes before the binary (e.g. "timeout 20 ").
inline CliResult run_pcrit_with(const std::string& prefix, const std::string& args) {
  const std::string cmd = prefix + std::string(PCRIT_EXE) + " " + args + " 2>&1";
  CliResult r{-1, {}};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CliResult run_pcrit(const std::string& args) { return run_pcrit_with("", args); }

// A scene file in the test's temporary directory.
inline std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

inline std::string source_path(const std::string& rel) { return std::string(PCRIT_SOURCE_DIR) + "/" + rel; }

}  // namespace pcrit::test
