// SPDX-License-Identifier: MIT
#include "deroa/geometry/input_file.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <optional>

#include <fcntl.h>
#include <unistd.h>

#include "deroa/geometry/error.hpp"

namespace deroa::geometry {

namespace fs = std::filesystem;

namespace {

std::string kindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::regular:
      return "is a file";
    case fs::file_type::directory:
      return "is a directory";
    case fs::file_type::character:
      return "is a character device";
    case fs::file_type::block:
      return "is a block device";
    case fs::file_type::fifo:
      return "is a FIFO (named pipe)";
    case fs::file_type::socket:
      return "is a socket";
    default:
      return "is not a regular file";
  }
}

// Why `path` is not of type `wanted`, or nothing when it is.
std::optional<std::string> problemWith(const fs::path& path, fs::file_type wanted,
                                       const std::string& what, const std::string& if_missing) {
  std::error_code ec;
  const fs::file_type type = fs::status(path, ec).type();
  if (type == wanted) return std::nullopt;
  if (type == fs::file_type::not_found) {
    std::error_code link_ec;
    if (fs::is_symlink(fs::symlink_status(path, link_ec))) {
      return "is a symbolic link to '" + fs::read_symlink(path, link_ec).string() +
             "', which does not exist (" + ec.message() + ")";
    }
    return if_missing.empty() ? "not found (" + ec.message() + ")" : if_missing;
  }
  if (ec) return "cannot be accessed (" + ec.message() + ")";  // a link loop, no permission
  return kindOf(type) + ", expected " + what;
}

void require(const fs::path& path, fs::file_type wanted, const std::string& what,
             const std::string& if_missing) {
  if (const auto problem = problemWith(path, wanted, what, if_missing)) {
    throw InputError(path.string(), *problem);
  }
}

}  // namespace

void requireRegularFile(const fs::path& path, const std::string& what,
                        const std::string& if_missing) {
  require(path, fs::file_type::regular, what, if_missing);
}

void requireFolder(const fs::path& path, const std::string& what, const std::string& if_missing) {
  require(path, fs::file_type::directory, what, if_missing);
}

void readInputFileChunks(const fs::path& path, const std::string& what,
                         const std::function<void(const char* data, std::size_t size)>& consume) {
  requireRegularFile(path, what);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw InputError(path.string(), std::string("cannot be opened (") + std::strerror(errno) + ")");
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  std::array<char, 1 << 16> buffer{};
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n == 0) return;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw InputError(path.string(), std::string("cannot be read (") + std::strerror(errno) + ")");
    }
    consume(buffer.data(), static_cast<std::size_t>(n));
  }
}

std::string readInputFile(const fs::path& path, const std::string& what) {
  std::string text;
  readInputFileChunks(path, what,
                      [&](const char* data, std::size_t size) { text.append(data, size); });
  return text;
}

}  // namespace deroa::geometry
