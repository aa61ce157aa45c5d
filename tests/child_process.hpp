// A program started by a test, its output captured to a file, stopped (and if need be killed) within bounds.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace gazecast::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args, const std::string& output_path)
      : output_path_(output_path) {
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = ::open(output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(program.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
  }
  ~ChildProcess() {
    if (running_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Waits for the program to end by itself; kills it after `seconds`. Returns its exit code (-1: killed).
  int Wait(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (running_) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        running_ = false;
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        running_ = false;
        exit_code_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return exit_code_;
  }
  // SIGINT, then wait as above.
  int Stop(double seconds) {
    if (running_) kill(pid_, SIGINT);
    return Wait(seconds);
  }
  bool Running() {
    if (running_ && waitpid(pid_, nullptr, WNOHANG) == pid_) running_ = false;
    return running_;
  }
  std::string Output() const {
    std::ifstream in(output_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string output_path_;
  pid_t pid_ = -1;
  bool running_ = true;
  int exit_code_ = -1;
};

inline std::string Bin(const std::string& name) { return std::string(GAZECAST_BIN_DIR) + "/" + name; }

// A DDS domain of the test's own, so that tests running at the same time do not hear each other.
inline int UniqueDomain(int offset) { return 1 + (static_cast<int>(getpid()) * 7 + offset) % 200; }

}  // namespace gazecast::testing
