#pragma once
// Running the built `blue` (BLUE_EXE, set per test target) as a user would, for the tools
// tests: each argument passed as one shell word, no standard input, stdout and stderr kept.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace blue::test {

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `s` as one single-quoted shell word.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A fresh empty folder <tmp>/<prefix>-<pid>/<name>.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// One run of the built program.
struct BlueRun {
  int code = -1;  ///< exit code; 128 + N when killed by signal N
  std::string out, err;
};

/// Runs `blue` with `args` (each one argument), with `env` ("NAME=value ...") before it; the
/// outputs go to files in a fresh scratch folder under `prefix`.
inline BlueRun run_blue_exe(const std::string& prefix, const std::vector<std::string>& args,
                            const std::string& env = "") {
  static int n = 0;
  const std::filesystem::path d = scratch_dir(prefix, "run" + std::to_string(n++));
  std::string cmd = env.empty() ? std::string() : "env " + env + " ";
  cmd += shell_quote(BLUE_EXE);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " </dev/null >" + shell_quote((d / "out").string()) + " 2>" + shell_quote((d / "err").string());
  const int rc = std::system(cmd.c_str());
  BlueRun r;
  r.code = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
  r.out = read_file(d / "out");
  r.err = read_file(d / "err");
  return r;
}

}  // namespace blue::test
