// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace deroa::geometry {

/// A sibling path to write before renaming onto `target`: "<target>.tmp-<pid>".
std::filesystem::path temporarySibling(const std::filesystem::path& target);

/// An exclusive claim on an output path for the life of a run: a second deroa run that asks
/// for the same output while this one holds it is refused at once, so two runs never write
/// the same folder and neither loses its result without a word. The claim is a `flock`ed file
/// "<target>.lock" beside the target (holding the owner's pid), removed when the claim ends,
/// and by the interrupt handler (removeTemporariesOnInterrupt) when the run is stopped.
class OutputLock {
 public:
  OutputLock() = default;
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

 private:
  friend OutputLock lockOutput(const std::filesystem::path& target);
  void release() noexcept;

  int fd_ = -1;
  int slot_ = -1;
  std::filesystem::path lock_;
  std::filesystem::path created_;  ///< topmost folder made for the target; removed if left empty
};

/// Claims `target` (see OutputLock), creating the folders it goes in.
/// @throws InputError naming `target` when another run holds it (with that run's pid) or when
///         the lock cannot be made there (the system's reason, e.g. "Not a directory").
OutputLock lockOutput(const std::filesystem::path& target);

/// Calls `write(tmp)` for a temporary sibling of `target`, then renames it onto `target`.
/// On any exception the temporary is removed and the previous `target` stays intact.
/// Works for files and for directories (a directory target is replaced whole).
/// A deroa::Error from `write` is rethrown (same kind) with the temporary's path in its message
/// replaced by `target`; a std::filesystem error (e.g. the final rename) becomes a deroa::Error
/// naming `target` and the system's reason.
void writeAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path&)>& write);

/// Writes the folder `dir` whole or not at all: its parent is created when missing, `fill`
/// fills an empty temporary sibling folder, which then replaces `dir` (writeAtomically).
/// @throws InputError naming `dir` when the parent cannot be created or the folder not written.
void writeFolderAtomically(const std::filesystem::path& dir,
                           const std::function<void(const std::filesystem::path&)>& fill);

/// Installs SIGINT/SIGTERM/SIGHUP handlers that delete the temporaries of writes in progress
/// and then end the process with the signal as before, so an interrupted run leaves the previous
/// output intact and no temporary behind; and ignores SIGXFSZ, so that a write past a file
/// size limit fails (EFBIG) and is reported instead of killing the process. Called once by the
/// CLI.
void removeTemporariesOnInterrupt();

/// Why writing `file` failed, as the system words it (" (No space left on device)",
/// " (File too large)", ...), or "" when the cause cannot be told. For libraries that report a
/// failed write without errno (GDAL): errno itself when it holds a write error, else a full
/// file system, else a file size limit (RLIMIT_FSIZE) that `file` has come within 1 MiB of.
std::string writeFailureReason(const std::filesystem::path& file);

/// Writes a whole text file atomically. Throws deroa::Error naming the file and the system's
/// reason ("No space left on device", "File too large", ...) on failure.
void writeTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace deroa::geometry
