// SPDX-License-Identifier: MIT
#include "deroa/geometry/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <system_error>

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

// Recursive delete with system calls only (no allocation), for the signal handler.
void removeTree(int dir_fd, const char* name) {
  struct stat st;
  if (fstatat(dir_fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    const int fd = openat(dir_fd, name, O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
      if (DIR* d = fdopendir(fd)) {
        while (dirent* e = readdir(d)) {
          if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
            removeTree(fd, e->d_name);
          }
        }
        closedir(d);
      } else {
        close(fd);
      }
    }
    unlinkat(dir_fd, name, AT_REMOVEDIR);
  } else {
    unlinkat(dir_fd, name, 0);
  }
}

extern "C" void onInterrupt(int sig) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i].load()) removeTree(AT_FDCWD, g_paths[i]);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void removeTemporariesOnInterrupt() {
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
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
  try {
    write(tmp);
    if (fs::is_directory(target) && fs::is_directory(tmp)) {
      // rename() cannot replace a non-empty directory: move the old one aside first.
      const fs::path old = tmp.string() + "-old";
      fs::remove_all(old, ec);
      fs::rename(target, old);
      fs::rename(tmp, target);
      releaseSlot(slot);
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, target);
      releaseSlot(slot);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    releaseSlot(slot);
    throw;
  }
}

void writeTextFile(const fs::path& path, const std::string& text) {
  writeAtomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(path.string() + ": cannot write file");
  });
}

}  // namespace deroa::geometry
