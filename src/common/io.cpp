#include "common/io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "common/config_error.h"

namespace hrisim {
namespace {

std::string Reason(int err) { return std::strerror(err); }

// Closes on every path out of a function.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  // close(2) can report a deferred write error (NFS, quotas): it is part of the write.
  int Close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

 private:
  int fd_;
};

std::string ModeProblem(mode_t mode, PathKind want) {
  if (want == PathKind::kDirectory) return S_ISDIR(mode) ? "" : "it is not a directory";
  if (S_ISDIR(mode)) return "it is a directory";
  if (!S_ISREG(mode)) return "not a regular file (a device, FIFO or socket)";
  return "";
}

}  // namespace

std::string PathKindProblem(const std::string& path, PathKind want) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Reason(errno);
  return ModeProblem(st.st_mode, want);
}

std::string ReadFile(const std::string& path, const std::string& what) {
  auto fail = [&](const std::string& why) -> std::string {
    throw ConfigError(fmt::format("{}: cannot read {}: {}", path, what, why));
  };
  // O_NONBLOCK: opening a FIFO without a writer must not hang; fstat then refuses it.
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) return fail(Reason(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return fail(Reason(errno));
  if (const std::string why = ModeProblem(st.st_mode, PathKind::kRegularFile); !why.empty()) return fail(why);
  if (static_cast<unsigned long long>(st.st_size) > kMaxInputFileBytes)
    return fail(fmt::format("{} bytes is more than the limit of {} bytes", st.st_size, kMaxInputFileBytes));
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(Reason(errno));
    if (n == 0) break;
    // A file growing while it is read is held to the same limit.
    if (text.size() + static_cast<std::size_t>(n) > kMaxInputFileBytes)
      return fail(fmt::format("more than the limit of {} bytes", kMaxInputFileBytes));
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& step, int err) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: {} failed: {}", path, step, Reason(err)));
  };
  Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (fd.get() < 0) throw std::runtime_error(fmt::format("{}: cannot open for writing: {}", tmp, Reason(errno)));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd.get(), content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write", n < 0 ? errno : ENOSPC);
    written += static_cast<std::size_t>(n);
  }
  if (fd.Close() != 0) fail("close", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename into place", errno);
}

void MakeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create directory: {}", path, ec.message()));
}

}  // namespace hrisim
