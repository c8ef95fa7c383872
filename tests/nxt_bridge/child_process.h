// Test helper: a child process (the real teamd or fake-nxt binary) with its stdout and stderr
// collected by reader threads, line waits with a real-time budget, signals, exit status.
// Killed (SIGKILL) and reaped on destruction. Thread-safe.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace teamd::nxt::testing {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv) : argv_(std::move(argv)) {
    std::vector<char*> args;  // built before fork: the child only calls async-signal-safe code
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      dup2(err[1], 2);
      close(out[0]);
      close(err[0]);
      close(out[1]);
      close(err[1]);
      execv(args[0], args.data());
      _exit(127);
    }
    close(out[1]);
    close(err[1]);
    readers_.emplace_back([this, fd = out[0]] { pump(fd, stdout_); });
    readers_.emplace_back([this, fd = err[0]] { pump(fd, stderr_); });
  }
  ~ChildProcess() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      wait_exit(5000);
    }
    for (auto& t : readers_) t.join();
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void kill(int signal) {
    if (pid_ > 0 && !status_) ::kill(pid_, signal);
  }

  std::string out() const {
    std::lock_guard lock(mutex_);
    return stdout_;
  }
  std::string err() const {
    std::lock_guard lock(mutex_);
    return stderr_;
  }

  // Waits until stdout (or stderr) contains `text`; false after `limit_ms`.
  bool wait_for(const std::string& text, int limit_ms, bool in_stderr = false) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, std::chrono::milliseconds(limit_ms), [&] {
      return (in_stderr ? stderr_ : stdout_).find(text) != std::string::npos || closed_ == 2;
    }) && (in_stderr ? stderr_ : stdout_).find(text) != std::string::npos;
  }

  // Waits until stdout or stderr contains `text`.
  bool wait_for_any(const std::string& text, int limit_ms) {
    std::unique_lock lock(mutex_);
    auto seen = [&] {
      return stdout_.find(text) != std::string::npos || stderr_.find(text) != std::string::npos;
    };
    return changed_.wait_for(lock, std::chrono::milliseconds(limit_ms), [&] {
      return seen() || closed_ == 2;
    }) && seen();
  }

  // The first stdout line that starts with `prefix`, without it.
  std::optional<std::string> line_after(const std::string& prefix, int limit_ms) {
    if (!wait_for(prefix, limit_ms)) return std::nullopt;
    std::lock_guard lock(mutex_);
    const std::size_t at = stdout_.find(prefix) + prefix.size();
    const std::size_t end = stdout_.find('\n', at);
    if (end == std::string::npos) return std::nullopt;
    return stdout_.substr(at, end - at);
  }

  // The exit status (128 + signal when killed); nullopt after `limit_ms`.
  std::optional<int> wait_exit(int limit_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(limit_ms);
    while (!status_) {
      int st = 0;
      const pid_t r = waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        break;
      }
      if (r < 0) {
        status_ = -1;
        break;
      }
      if (std::chrono::steady_clock::now() >= end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return status_;
  }

 private:
  void pump(int fd, std::string& into) {
    char buf[4096];
    for (;;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n <= 0) break;
      std::lock_guard lock(mutex_);
      into.append(buf, static_cast<std::size_t>(n));
      changed_.notify_all();
    }
    close(fd);
    std::lock_guard lock(mutex_);
    ++closed_;
    changed_.notify_all();
  }

  std::vector<std::string> argv_;
  pid_t pid_ = -1;
  std::optional<int> status_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::string stdout_, stderr_;
  int closed_ = 0;
  std::vector<std::thread> readers_;
};

}  // namespace teamd::nxt::testing
