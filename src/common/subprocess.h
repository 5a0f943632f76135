// A child process spoken to over pipes, one line at a time, with deadlines (the external planner
// protocol, docs/external-planners.md). Started the way posix_spawn starts one (clone with a
// shared address space, the caller waiting until the exec; no fork of a threaded process), in
// its own process group and with PR_SET_PDEATHSIG, so it is killed when the thread that started
// it dies (hrisim SIGKILLed included). Its stdin, stdout and stderr are pipes opened
// close-on-exec, so a child started by one worker thread never inherits another child's pipe
// ends; stderr is drained while we wait, into a tail kept for error messages. Writes to a child
// that died raise no SIGPIPE (the signal is blocked on the writing thread and consumed). The
// destructor closes stdin, gives the child a moment to exit, kills it otherwise; whenever it is
// reaped, what is left of its process group (children it forked) is killed first: no zombies,
// no strays.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hrisim {

// The child failed: could not start, died, closed its output, or missed a deadline. what() says
// which, with the child's exit status and the tail of its stderr when there is one.
class ProcessError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts argv[0] (searched in PATH when it has no '/') in `working_directory` ("" = ours).
  // Throws ProcessError when it cannot be started (no such program, not executable).
  ChildProcess(const std::vector<std::string>& argv, const std::string& working_directory);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Writes all of `text` to the child's stdin before `deadline`; throws ProcessError when the
  // child closed it, died or the deadline passed.
  void Write(const std::string& text, Clock::time_point deadline);
  // The next line of the child's stdout without its '\n'; throws ProcessError on end of file
  // (the child exited or closed stdout), when the line exceeds max_line_bytes, or at `deadline`.
  std::string ReadLine(Clock::time_point deadline, std::size_t max_line_bytes = 1 << 26);
  // The last bytes the child wrote to stderr (up to kStderrTail), as read so far.
  std::string StderrTail();
  // "exited with status 3" / "killed by signal 11 (Segmentation fault)" once the child has
  // ended (waits up to `wait` for it), "" while it runs.
  std::string ExitDescription(std::chrono::milliseconds wait = std::chrono::milliseconds(200));
  // Closes stdin, waits up to `grace` for the child to exit, then kills it; always kills what
  // is left of its process group and reaps it. Idempotent.
  void Stop(std::chrono::milliseconds grace);
  bool running() const { return pid_ > 0 && !reaped_; }

  static constexpr std::size_t kStderrTail = 2000;

 private:
  void DrainStderr();
  bool Reap(bool block);
  [[noreturn]] void Fail(const std::string& what);

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;  // our ends: the child's stdin, stdout, stderr
  bool reaped_ = false;
  int status_ = 0;
  std::string pending_;  // stdout read past the last line
  std::string stderr_tail_;
};

// Runs argv to completion without a shell (argv[0] is a path, not searched in PATH), with our
// stdin, stdout and stderr, started with posix_spawn like ChildProcess (no fork of a threaded
// process); waits for it. Its exit status, or -1 when it could not be started or did not exit
// (killed by a signal).
int RunToCompletion(const std::vector<std::string>& argv);

}  // namespace hrisim
