// SPDX-License-Identifier: MIT
#include "deroa/geometry/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <system_error>

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "deroa/geometry/error.hpp"

namespace deroa::geometry {

namespace fs = std::filesystem;

namespace {

// Temporaries of writes in progress, readable from a signal handler: fixed slots of plain
// characters, each published by a flag.
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_used[kSlots];
std::mutex g_slots_mutex;

int claimSlot(const fs::path& tmp) {
  const std::string s = tmp.string();
  if (s.size() >= kPathMax) return -1;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (!g_used[i].load()) {
      std::memcpy(g_paths[i], s.c_str(), s.size() + 1);
      g_used[i].store(true);
      return i;
    }
  }
  return -1;  // more nested writes than slots: that one is not cleaned on a signal
}

void releaseSlot(int slot) {
  if (slot >= 0) g_used[slot].store(false);
}

// Messages name the output the user asked for, not its temporary sibling.
std::string namingTarget(std::string message, const fs::path& tmp, const fs::path& target) {
  const std::string from = tmp.string();
  const std::string to = target.string();
  for (std::size_t at = message.find(from); at != std::string::npos;
       at = message.find(from, at + to.size())) {
    message.replace(at, from.size(), to);
  }
  return message;
}

// A directory entry as getdents64(2) returns it.
struct LinuxDirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

bool isDotOrDotDot(const char* n) {
  return n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0'));
}

// Recursive delete for the signal handler: system calls only. opendir/readdir allocate, and
// a signal that lands inside malloc would deadlock the handler on malloc's lock. Returns
// whether `name` is gone.
bool removeTree(int dir_fd, const char* name) {
  struct stat st;
  if (fstatat(dir_fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return true;
  if (!S_ISDIR(st.st_mode)) return unlinkat(dir_fd, name, 0) == 0;
  const int fd = openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buf[4096];
    // Read from the start again after a pass that removed something: entries removed while
    // reading can make the kernel skip others. Entries that cannot be removed end the loop.
    for (bool removed = true; removed;) {
      removed = false;
      lseek(fd, 0, SEEK_SET);
      for (long n; (n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;) {
        for (long at = 0; at < n;) {
          const auto* e = reinterpret_cast<const LinuxDirent64*>(buf + at);
          if (!isDotOrDotDot(e->d_name) && removeTree(fd, e->d_name)) removed = true;
          at += e->d_reclen;
        }
      }
    }
    close(fd);
  }
  return unlinkat(dir_fd, name, AT_REMOVEDIR) == 0;
}

extern "C" void onInterrupt(int sig) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i].load()) removeTree(AT_FDCWD, g_paths[i]);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

constexpr int kCleanedSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Holds the cleaned signals back in this thread while alive; they arrive when it ends.
class SignalBlock {
 public:
  SignalBlock() {
    sigset_t set;
    sigemptyset(&set);
    for (const int sig : kCleanedSignals) sigaddset(&set, sig);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

void removeTemporariesOnInterrupt() {
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  for (const int sig : kCleanedSignals) sigaction(sig, &sa, nullptr);
  // Past a file size limit (ulimit -f) a write then fails with EFBIG and is reported like a
  // full disk, instead of SIGXFSZ killing the process with its temporaries left behind.
  std::signal(SIGXFSZ, SIG_IGN);
}

fs::path temporarySibling(const fs::path& target) {
  fs::path t = target;
  if (!t.has_filename()) t = t.parent_path();  // "dir/" → "dir"
  return t.parent_path() / (t.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

void writeAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  const fs::path tmp = fs::absolute(temporarySibling(target));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  const int slot = claimSlot(tmp);
  auto cleanUp = [&] {
    fs::remove_all(tmp, ec);
    releaseSlot(slot);
  };
  try {
    write(tmp);
    if (fs::is_directory(target) && fs::is_directory(tmp)) {
      // rename() cannot replace a non-empty directory: move the old one aside first, and back
      // when the new one cannot take its place.
      const fs::path old = tmp.string() + "-old";
      fs::remove_all(old, ec);
      {
        // No signal between the two renames: a handler there would find the target gone.
        const SignalBlock block;
        fs::rename(target, old);
        try {
          fs::rename(tmp, target);
        } catch (...) {
          fs::rename(old, target, ec);
          throw;
        }
        releaseSlot(slot);
      }
      const int old_slot = claimSlot(old);  // a signal now removes what is left of it
      fs::remove_all(old, ec);
      releaseSlot(old_slot);
    } else {
      fs::rename(tmp, target);
      releaseSlot(slot);
    }
  } catch (const InputError& e) {
    cleanUp();
    throw InputError("", namingTarget(e.what(), tmp, target));
  } catch (const Error& e) {
    cleanUp();
    throw Error(namingTarget(e.what(), tmp, target));
  } catch (const fs::filesystem_error& e) {
    cleanUp();
    throw Error(target.string() + ": cannot write the output (" + e.code().message() + ")");
  } catch (...) {
    cleanUp();
    throw;
  }
}

void writeFolderAtomically(const fs::path& dir, const std::function<void(const fs::path&)>& fill) {
  const fs::path parent = fs::absolute(dir).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent, ec)) {
    throw InputError(dir.string(), "cannot create the output folder " + parent.string());
  }
  writeAtomically(dir, [&](const fs::path& tmp) {
    if (!fs::create_directory(tmp, ec) || ec) {
      throw InputError(dir.string(), "output location is not writable (" + ec.message() + ")");
    }
    fill(tmp);
  });
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : fd_(other.fd_),
      slot_(other.slot_),
      lock_(std::move(other.lock_)),
      created_(std::move(other.created_)) {
  other.fd_ = -1;
  other.slot_ = -1;
}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    std::swap(fd_, other.fd_);
    std::swap(slot_, other.slot_);
    std::swap(lock_, other.lock_);
    std::swap(created_, other.created_);
  }
  return *this;
}

OutputLock::~OutputLock() {
  release();
}

void OutputLock::release() noexcept {
  if (fd_ >= 0) {
    // Unlinked while still locked: a run that opened the file meanwhile finds it stale.
    ::unlink(lock_.c_str());
    ::close(fd_);
    releaseSlot(slot_);
    fd_ = -1;
    slot_ = -1;
  }
  // Folders made for an output that was never written (a failed run) go again, when empty.
  std::error_code ec;
  for (fs::path p = lock_.parent_path(); !created_.empty() && fs::is_empty(p, ec) && !ec;
       p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == created_) break;
  }
  created_.clear();
}

OutputLock lockOutput(const fs::path& target) {
  std::error_code ec;
  fs::path t = fs::weakly_canonical(fs::absolute(target, ec), ec);
  if (ec) {
    throw InputError(target.string(), "cannot resolve the output path (" + ec.message() + ")");
  }
  if (!t.has_filename()) t = t.parent_path();
  OutputLock lock;
  lock.lock_ = t.parent_path() / (t.filename().string() + ".lock");
  for (fs::path p = t.parent_path(); !fs::exists(p, ec) && p != p.parent_path();
       p = p.parent_path()) {
    lock.created_ = p;
  }
  fs::create_directories(t.parent_path(), ec);
  if (ec) {
    lock.created_.clear();
    throw InputError(target.string(), "cannot create the folder it goes in (" + ec.message() + ")");
  }
  for (;;) {
    lock.fd_ = ::open(lock.lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock.fd_ < 0) {
      const int err = errno;
      lock.release();
      throw InputError(target.string(),
                       "cannot write there (" + std::string(std::strerror(err)) + ")");
    }
    if (::flock(lock.fd_, LOCK_EX | LOCK_NB) != 0) {
      char pid[32] = {};
      const ssize_t n = ::pread(lock.fd_, pid, sizeof pid - 1, 0);
      ::close(lock.fd_);
      lock.fd_ = -1;
      lock.release();
      const std::string owner =
          n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")" : "";
      throw InputError(target.string(), "another deroa run" + owner +
                                            " is writing this output; "
                                            "wait for it to finish or choose another --out");
    }
    struct stat held {
    }, named{};
    if (::fstat(lock.fd_, &held) == 0 && ::stat(lock.lock_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      break;
    }
    ::close(lock.fd_);  // the owner removed it after we opened it: take a fresh one
    lock.fd_ = -1;
  }
  // The pid only words the message of a run that is refused: the lock holds without it.
  const std::string pid = std::to_string(::getpid());
  [[maybe_unused]] const bool pid_written =
      ::ftruncate(lock.fd_, 0) == 0 && ::pwrite(lock.fd_, pid.data(), pid.size(), 0) > 0;
  lock.slot_ = claimSlot(lock.lock_);
  return lock;
}

std::string writeFailureReason(const fs::path& file) {
  const int err = errno;
  auto reason = [](int e) { return std::string(" (") + std::strerror(e) + ")"; };
  if (err == ENOSPC || err == EFBIG || err == EDQUOT || err == EIO || err == EROFS) {
    return reason(err);
  }
  std::error_code ec;
  const fs::path dir = fs::absolute(file, ec).parent_path();
  struct statvfs fs_info {};
  if (::statvfs(dir.c_str(), &fs_info) == 0 && fs_info.f_bavail == 0) return reason(ENOSPC);
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const auto size = fs::file_size(file, ec);
    if (!ec && size + (std::uintmax_t{1} << 20) >= limit.rlim_cur) return reason(EFBIG);
  }
  return "";
}

void writeTextFile(const fs::path& path, const std::string& text) {
  writeAtomically(path, [&](const fs::path& tmp) {
    // POSIX calls rather than a stream: a full disk or a file size limit must end the run with
    // the system's reason, and a stream keeps only "failed".
    auto fail = [&](const char* what) {
      throw Error(path.string() + ": cannot " + what + " the file (" + std::strerror(errno) + ")");
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail("create");
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (n == 0) errno = ENOSPC;
        const int err = errno;
        ::close(fd);
        errno = err;
        fail("write");
      }
      done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) fail("write");
  });
}

}  // namespace deroa::geometry
