#include "common/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <thread>

#include <fmt/core.h>

extern char** environ;

namespace hrisim {
namespace {

void CloseFd(int* fd) {
  if (*fd >= 0) ::close(*fd);
  *fd = -1;
}

int MillisecondsUntil(ChildProcess::Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - ChildProcess::Clock::now());
  return static_cast<int>(std::max<long>(0, std::min<long>(left.count() + 1, 1 << 30)));
}

// SIGPIPE blocked on this thread while it lives; a SIGPIPE our write raised is consumed
// before the mask is restored, so it is never delivered (the write returns EPIPE instead).
class BlockSigpipe {
 public:
  BlockSigpipe() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~BlockSigpipe() {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_, nullptr, &zero) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }

 private:
  sigset_t pipe_, old_;
};

// What the child does between clone and exec. It shares our memory (CLONE_VM, as posix_spawn
// does) and this thread waits until it has exec'd (CLONE_VFORK), so it makes only
// async-signal-safe calls and allocates nothing.
struct SpawnArgs {
  char* const* argv = nullptr;
  const char* directory = nullptr;  // nullptr: ours
  int stdin_fd = -1, stdout_fd = -1, stderr_fd = -1;
  int report_fd = -1;  // close-on-exec: the errno of a failed chdir or exec, else closed by the exec
  pid_t parent = -1;
};

// The child's code is not instrumented: the sanitizers' stack and shadow bookkeeping belongs
// to the waiting thread.
#define HRISIM_CHILD_CODE __attribute__((no_sanitize("address", "undefined")))

// The errno of a failed step to the parent, then the end.
[[noreturn]] HRISIM_CHILD_CODE void ReportAndExit(int fd, int e) {
  const ssize_t ignored = ::write(fd, &e, sizeof e);
  (void)ignored;
  ::_exit(127);
}

HRISIM_CHILD_CODE int SpawnedChild(void* arg) {
  const SpawnArgs& a = *static_cast<const SpawnArgs*>(arg);
  // Default handling for every signal we handle or ignore (SIGPIPE), so none of our handlers
  // runs in the child; the mask stays full (set by the parent) until just before exec.
  for (int sig = 1; sig < NSIG; ++sig) {
    struct sigaction sa {};
    if (::sigaction(sig, nullptr, &sa) != 0) continue;
    if (sa.sa_handler != SIG_DFL && (sa.sa_handler != SIG_IGN || sig == SIGPIPE)) {
      sa.sa_handler = SIG_DFL;
      sa.sa_flags = 0;
      ::sigaction(sig, &sa, nullptr);
    }
  }
  // Its own process group, ended as a whole when the planner ends (a child it forked too), and
  // SIGKILL when the thread that started it dies, a SIGKILLed hrisim included
  // (docs/external-planners.md "Failures").
  if (::setpgid(0, 0) != 0) ReportAndExit(a.report_fd, errno);
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) ReportAndExit(a.report_fd, errno);
  if (::getppid() != a.parent) ::_exit(127);  // hrisim died before the prctl took effect
  // dup2 clears close-on-exec on 0, 1, 2, except when the pipe end already is that number.
  const int ends[3] = {a.stdin_fd, a.stdout_fd, a.stderr_fd};
  for (int fd = 0; fd < 3; ++fd)
    if ((ends[fd] == fd ? ::fcntl(fd, F_SETFD, 0) : ::dup2(ends[fd], fd)) < 0) ReportAndExit(a.report_fd, errno);
  // Nothing else of ours leaks into it: the report pipe moves to 3 (still close-on-exec), the
  // rest is closed.
  if (a.report_fd != 3 && (::dup3(a.report_fd, 3, O_CLOEXEC) < 0)) ReportAndExit(a.report_fd, errno);
  const SpawnArgs moved{a.argv, a.directory, 0, 1, 2, 3, a.parent};
  ::closefrom(4);
  if (moved.directory && ::chdir(moved.directory) != 0) ReportAndExit(3, errno);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execvp(moved.argv[0], moved.argv);
  ReportAndExit(3, errno);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& working_directory) {
  if (argv.empty()) throw ProcessError("empty command");
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1}, report[2] = {-1, -1};
  const auto close_all = [&] {
    for (int* p : {in, out, err, report}) {
      CloseFd(&p[0]);
      CloseFd(&p[1]);
    }
  };
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0 ||
      pipe2(report, O_CLOEXEC) != 0) {
    const int e = errno;
    close_all();
    throw ProcessError(fmt::format("cannot create pipes: {}", std::strerror(e)));
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  SpawnArgs spawn;
  spawn.argv = args.data();
  spawn.directory = working_directory.empty() ? nullptr : working_directory.c_str();
  spawn.stdin_fd = in[0];
  spawn.stdout_fd = out[1];
  spawn.stderr_fd = err[1];
  spawn.report_fd = report[1];
  spawn.parent = ::getpid();
  // The child's stack until it execs (execvp's PATH search uses it); glibc's posix_spawn
  // starts its child the same way. posix_spawn itself cannot set PR_SET_PDEATHSIG.
  std::vector<char> stack(256 * 1024);
  const auto top = reinterpret_cast<uintptr_t>(stack.data() + stack.size()) & ~uintptr_t{15};
  sigset_t all, old;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &old);  // no signal handler of ours runs in the child
  pid_ = ::clone(SpawnedChild, reinterpret_cast<void*>(top), CLONE_VM | CLONE_VFORK | SIGCHLD, &spawn);
  const int clone_errno = errno;
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  CloseFd(&in[0]);
  CloseFd(&out[1]);
  CloseFd(&err[1]);
  CloseFd(&report[1]);
  int exec_errno = 0;
  if (pid_ > 0) {
    ssize_t n;
    do n = ::read(report[0], &exec_errno, sizeof exec_errno);
    while (n < 0 && errno == EINTR);
    if (n != static_cast<ssize_t>(sizeof exec_errno)) exec_errno = 0;  // closed by the exec: it runs
  }
  CloseFd(&report[0]);
  in_ = in[1];
  out_ = out[0];
  err_ = err[0];
  if (pid_ <= 0 || exec_errno != 0) {
    if (pid_ > 0) Reap(true);
    pid_ = -1;
    CloseFd(&in_);
    CloseFd(&out_);
    CloseFd(&err_);
    throw ProcessError(fmt::format("cannot start '{}'{}: {}", argv[0],
                                   working_directory.empty() ? "" : " in " + working_directory,
                                   std::strerror(pid_ <= 0 && exec_errno == 0 ? clone_errno : exec_errno)));
  }
  for (int fd : {in_, out_, err_}) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() { Stop(std::chrono::milliseconds(500)); }

void ChildProcess::DrainStderr() {
  char buf[4096];
  while (err_ >= 0) {
    const ssize_t n = ::read(err_, buf, sizeof buf);
    if (n > 0) {
      stderr_tail_.append(buf, static_cast<std::size_t>(n));
      if (stderr_tail_.size() > 2 * kStderrTail) stderr_tail_.erase(0, stderr_tail_.size() - kStderrTail);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) CloseFd(&err_);  // the child closed stderr (or ended)
    return;                      // EAGAIN: nothing more for now
  }
}

std::string ChildProcess::StderrTail() {
  DrainStderr();
  if (stderr_tail_.size() <= kStderrTail) return stderr_tail_;
  return stderr_tail_.substr(stderr_tail_.size() - kStderrTail);
}

bool ChildProcess::Reap(bool block) {
  if (pid_ <= 0 || reaped_) return true;
  siginfo_t info{};
  int r;
  do r = ::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT | (block ? 0 : WNOHANG));
  while (r < 0 && errno == EINTR);
  if (r < 0) {
    if (errno == ECHILD) reaped_ = true, status_ = 0;
    return reaped_;
  }
  if (info.si_pid != pid_) return false;  // still running
  // It has ended and is not reaped yet, so its process group id is still its own: whatever it
  // started and left running (a forked child, a wrapper's program) ends with it.
  ::kill(-pid_, SIGKILL);
  int status = 0;
  pid_t w;
  do w = ::waitpid(pid_, &status, 0);
  while (w < 0 && errno == EINTR);
  reaped_ = true;
  status_ = w == pid_ ? status : 0;
  return true;
}

std::string ChildProcess::ExitDescription(std::chrono::milliseconds wait) {
  const auto until = Clock::now() + wait;
  while (!Reap(false) && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (!reaped_) return "";
  if (WIFEXITED(status_)) return fmt::format("exited with status {}", WEXITSTATUS(status_));
  if (WIFSIGNALED(status_))
    return fmt::format("killed by signal {} ({})", WTERMSIG(status_), strsignal(WTERMSIG(status_)));
  return "ended";
}

void ChildProcess::Fail(const std::string& what) {
  // The child's last words: what it still writes to stderr while it ends.
  const auto until = Clock::now() + std::chrono::milliseconds(200);
  while (err_ >= 0 && Clock::now() < until) {
    pollfd p{err_, POLLIN, 0};
    if (::poll(&p, 1, MillisecondsUntil(until)) <= 0) break;
    DrainStderr();
  }
  std::string message = what;
  const std::string exit = ExitDescription(std::chrono::milliseconds(50));
  if (!exit.empty()) message += "; the process " + exit;
  std::string tail = StderrTail();
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  if (!tail.empty()) message += "; its stderr ends: " + tail;
  throw ProcessError(message);
}

void ChildProcess::Write(const std::string& text, Clock::time_point deadline) {
  if (in_ < 0) Fail("its stdin is closed");
  BlockSigpipe guard;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(in_, text.data() + done, text.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EPIPE) Fail("it closed its stdin (no longer reads)");
    if (n < 0 && errno != EAGAIN) Fail(fmt::format("writing to it failed: {}", std::strerror(errno)));
    // A full pipe: wait for room, emptying its stderr meanwhile so it cannot block on that.
    pollfd p[2] = {{in_, POLLOUT, 0}, {err_, POLLIN, 0}};
    const int timeout = MillisecondsUntil(deadline);
    if (timeout == 0) Fail("it did not read its input in time");
    if (::poll(p, err_ >= 0 ? 2 : 1, timeout) < 0 && errno != EINTR) Fail("poll failed");
    if (err_ >= 0 && p[1].revents) DrainStderr();
  }
}

std::string ChildProcess::ReadLine(Clock::time_point deadline, std::size_t max_line_bytes) {
  char buf[65536];
  std::size_t scanned = 0;
  while (true) {
    const std::size_t nl = pending_.find('\n', scanned);
    if (nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    scanned = pending_.size();
    if (pending_.size() > max_line_bytes) Fail(fmt::format("its line is longer than {} bytes", max_line_bytes));
    if (out_ < 0) Fail("its stdout is closed");
    const ssize_t n = ::read(out_, buf, sizeof buf);
    if (n > 0) {
      pending_.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      CloseFd(&out_);
      Fail(pending_.empty() ? "it closed its output (ended?) before answering"
                            : "it closed its output in the middle of a line");
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN) Fail(fmt::format("reading from it failed: {}", std::strerror(errno)));
    pollfd p[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
    const int timeout = MillisecondsUntil(deadline);
    if (timeout == 0) Fail("no answer in time");
    if (::poll(p, err_ >= 0 ? 2 : 1, timeout) < 0 && errno != EINTR) Fail("poll failed");
    if (err_ >= 0 && p[1].revents) DrainStderr();
  }
}

void ChildProcess::Stop(std::chrono::milliseconds grace) {
  CloseFd(&in_);  // end of input: a well-behaved planner exits
  if (pid_ > 0 && !reaped_) {
    const auto until = Clock::now() + grace;
    while (!Reap(false) && Clock::now() < until) {
      DrainStderr();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!reaped_) {
      ::kill(-pid_, SIGKILL);  // its process group: a wrapper script's children too
      ::kill(pid_, SIGKILL);
      Reap(true);
    }
  }
  CloseFd(&out_);
  CloseFd(&err_);
}

int RunToCompletion(const std::vector<std::string>& argv) {
  if (argv.empty()) return -1;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace hrisim
