// A program started by a test (or a benchmark), its stdout and stderr captured in one file. It dies with
// its parent (PR_SET_PDEATHSIG) and is killed when this object goes, so no failure leaves a process behind.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace gazecast::testing {

class ChildProcess {
 public:
  // command[0] is the program's path.
  ChildProcess(const std::vector<std::string>& command, const std::string& output_path)
      : output_path_(output_path) {
    std::vector<char*> argv;
    for (const auto& word : command) argv.push_back(const_cast<char*>(word.c_str()));
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      // Only async-signal-safe calls between fork and exec: the parent may have Fast DDS threads.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int fd = ::open(output_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, STDOUT_FILENO);
        ::dup2(fd, STDERR_FILENO);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ChildProcess(const std::string& program, std::vector<std::string> args, const std::string& output_path)
      : ChildProcess(Prepend(program, std::move(args)), output_path) {}
  ~ChildProcess() { Stop(5.0); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool Started() const { return pid_ > 0; }
  bool Running() { return pid_ > 0 && !WaitForExit(0.0); }

  // The exit code (128 + signal if killed by one), or nothing if it still runs after `seconds`.
  std::optional<int> WaitForExit(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!exit_code_ && pid_ > 0) {
      int status = 0;
      const pid_t result = ::waitpid(pid_, &status, WNOHANG);
      if (result == pid_)
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      else if (result < 0 || std::chrono::steady_clock::now() >= deadline)
        break;
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return exit_code_;
  }

  // Waits for the program to end by itself, killing it after `seconds`; returns its exit code.
  int Wait(double seconds) {
    if (!WaitForExit(seconds)) Kill();
    return exit_code_.value_or(-1);
  }

  // `signal` (SIGINT: a clean stop), then SIGKILL after `grace_seconds`; returns the exit code.
  int Stop(double grace_seconds, int signal = SIGINT) {
    if (pid_ <= 0) return -1;
    if (!exit_code_) {
      ::kill(pid_, signal);
      if (!WaitForExit(grace_seconds)) Kill();
    }
    return exit_code_.value_or(-1);
  }

  // Waits until the output holds `text`, the process has ended, or `seconds` have passed.
  bool WaitForOutput(const std::string& text, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      if (Output().find(text) != std::string::npos) return true;
      if (WaitForExit(0.0)) return Output().find(text) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  std::string Output() const {
    std::ifstream in(output_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  static std::vector<std::string> Prepend(const std::string& program, std::vector<std::string> args) {
    args.insert(args.begin(), program);
    return args;
  }
  void Kill() {
    ::kill(pid_, SIGKILL);
    WaitForExit(5.0);
  }

  std::string output_path_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

inline std::string Bin(const std::string& name) {
  return std::string(GAZECAST_BIN_DIR) + "/" + name;
}

// A DDS domain away from the default one and from a killed run's leftovers. Two pids can map to the same
// domain, so DDS tests also hold ctest's `dds_bus` lock (tests/CMakeLists.txt) and never run at once.
inline int UniqueDomain(int offset) {
  return 1 + (static_cast<int>(getpid()) * 7 + offset) % 200;
}

}  // namespace gazecast::testing
