// Running the flexflight binary from a test: spawn it with stdout and stderr into a log file,
// wait for it (or kill it mid-run), read files back. FLEXFLIGHT_BINARY is the path of the built
// binary.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fftest {

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `flexflight args...` with stdout and stderr into `log`; -1 if it cannot be started.
inline pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const std::string binary = FLEXFLIGHT_BINARY;
  std::vector<std::string> a = args;
  a.insert(a.begin(), binary);
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// The exit code (-1 if it did not exit normally; *signaled tells whether a signal ended it).
inline int waitExit(pid_t pid, bool* signaled = nullptr) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (signaled) *signaled = WIFSIGNALED(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A run of `flexflight args...` that has ended: its exit code (-1 if it could not be started or
// did not exit normally) and its log.
struct Finished {
  int rc = -1;
  std::string log;
};

inline Finished runFlexflight(const std::vector<std::string>& args, const std::filesystem::path& log) {
  Finished r;
  const pid_t pid = spawn(args, log);
  if (pid <= 0) return r;
  r.rc = waitExit(pid);
  r.log = slurp(log);
  return r;
}

// Starts `flexflight args...`, waits until `file` (its checkpoint) exists, 60 s at most, lets it
// run on a little (so that rows past the checkpoint are written, which a resume must drop) and
// kills it with SIGKILL, which no handler of the master sees. A fatal failure if the run could not
// be started or killed or ended by itself first; call it in ASSERT_NO_FATAL_FAILURE.
inline void killAfter(const std::vector<std::string>& args, const std::filesystem::path& file,
                      const std::filesystem::path& log) {
  const pid_t pid = spawn(args, log);
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!std::filesystem::exists(file) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  bool signaled = false;
  waitExit(pid, &signaled);
  ASSERT_TRUE(signaled) << "the run finished before it could be killed; make it longer\n" << slurp(log);
}

}  // namespace fftest
