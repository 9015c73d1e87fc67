// A file size limit (RLIMIT_FSIZE) hit while unpacking an FMU ends `flexflight run` and
// `flexflight check` with a message naming the file and exit 1, not with SIGXFSZ.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {
struct Exit {
  bool signaled = false;
  int rc = -1;
  std::string log;
};

Exit runLimited(std::vector<std::string> args, rlim_t limit, const fs::path& log) {
  args.insert(args.begin(), FLEXFLIGHT_BINARY);
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit rl{limit, limit};
    setrlimit(RLIMIT_FSIZE, &rl);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Exit e;
  int status = 0;
  waitpid(pid, &status, 0);
  e.signaled = WIFSIGNALED(status);
  e.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  e.log = s.str();
  return e;
}
}  // namespace

TEST(FileSizeLimit, UnpackingAnFmuFailsWithAMessage) {
  const fs::path dir = fs::temp_directory_path() / ("ff_fsize_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string fmus = FLEXFLIGHT_TEST_FMU_DIR;
  // The FMUs' shared objects are larger than 16 KiB; their model descriptions are smaller.
  const std::vector<std::vector<std::string>> commands = {
      {"run", OSCILLATOR_SSD, "--fmu-dir", fmus, "--out", (dir / "out").string(), "--no-plot", "--quiet"},
      {"check", fmus + "/mass.fmu"}};
  for (const auto& args : commands) {
    const Exit e = runLimited(args, 16384, dir / "log.txt");
    EXPECT_FALSE(e.signaled) << args[0] << ": killed by a signal (SIGXFSZ?)\n" << e.log;
    EXPECT_EQ(e.rc, 1) << args[0] << "\n" << e.log;
    EXPECT_NE(e.log.find("while unpacking (File too large)"), std::string::npos) << args[0] << "\n" << e.log;
    EXPECT_NE(e.log.find("mass.fmu: cannot write "), std::string::npos) << args[0] << "\n" << e.log;
  }
  fs::remove_all(dir);
}
