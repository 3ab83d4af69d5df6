// SPDX-License-Identifier: MIT
// The bad-input catalogue (STYLE.md §9): every folder of tests/data/bad/ holds broken
// inputs and a case.yaml with the deroa command line, the expected exit code and the words the
// stderr message must contain. Each case runs the built binary on a scratch copy of its folder
// and checks: the exit code; for exit 1, exactly one stderr line "deroa: error: ..." holding
// every expected word; no output, no temporary and no other new file anywhere in the scratch
// folder; inputs unchanged; a previous output left byte for byte as it was.
//
// case.yaml:
//   what: one line saying what is broken
//   command: ["{deroa}", map, build, region.yaml, --out, "{out}"]   # run in the case copy
//   exit: 1
//   stderr: [region.yaml, cell_size_m]          # placeholders allowed
//   setup:                                      # optional
//     previous_output: true     # {out} exists beforehand (a previous output of the command's
//                               # kind: its marker file and one more), must survive
//     unrelated_output: true    # {out} exists beforehand holding a user's file, must survive
//     read_only_output: true    # {out} lies in a folder nobody may write to
//     file_size_limit_kb: 64    # RLIMIT_FSIZE in the child (SIGXFSZ ignored: writes get EFBIG)
//     tmpfs_kb: 64              # {out} lies on a tmpfs of that size (root only, else skipped)
//     symlinks: {name: target}  # symbolic links made in the case copy (after copying, since git
//                               # cannot hold a link loop): "loop.yaml: loop.yaml", "dem.tif:
//                               # /dev/zero"; the target is taken as written
//     fifos: [name]             # named pipes made in the case copy (a reader would block)
//     folders: [name]           # empty folders made in the case copy (git holds no empty folder)
// Placeholders: {deroa} the binary, {case} the case copy (also the working folder), {out} the
// output path, {samples} samples/, {bundle} the Andorra sample map bundle (built once per
// binary), {mission} the Andorra sample mission folder planned on it.
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "test_cli.hpp"
#include "test_support.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;

const fs::path kCatalogue = fs::path(DEROA_TEST_DATA) / "bad";

struct CaseSetup {
  bool previous_output = false;
  bool unrelated_output = false;
  bool read_only_output = false;
  std::optional<long> file_size_limit_kb;
  std::optional<long> tmpfs_kb;
  std::map<std::string, std::string> symlinks;
  std::vector<std::string> fifos;
  std::vector<std::string> folders;
};

struct BadCase {
  std::string name;  // folder name
  std::string what;
  std::vector<std::string> command;
  int exit_code = 1;
  std::vector<std::string> stderr_words;
  CaseSetup setup;
};

BadCase loadCase(const fs::path& dir) {
  const fs::path file = dir / "case.yaml";
  const YAML::Node y = YAML::LoadFile(file.string());
  BadCase c;
  c.name = dir.filename().string();
  c.what = y["what"].as<std::string>("");
  c.command = y["command"].as<std::vector<std::string>>();
  c.exit_code = y["exit"].as<int>(1);
  c.stderr_words = y["stderr"].as<std::vector<std::string>>(std::vector<std::string>{});
  if (const YAML::Node s = y["setup"]) {
    c.setup.previous_output = s["previous_output"].as<bool>(false);
    c.setup.unrelated_output = s["unrelated_output"].as<bool>(false);
    c.setup.read_only_output = s["read_only_output"].as<bool>(false);
    if (s["file_size_limit_kb"]) c.setup.file_size_limit_kb = s["file_size_limit_kb"].as<long>();
    if (s["tmpfs_kb"]) c.setup.tmpfs_kb = s["tmpfs_kb"].as<long>();
    c.setup.symlinks = s["symlinks"].as<std::map<std::string, std::string>>(c.setup.symlinks);
    c.setup.fifos = s["fifos"].as<std::vector<std::string>>(c.setup.fifos);
    c.setup.folders = s["folders"].as<std::vector<std::string>>(c.setup.folders);
  }
  return c;
}

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kCatalogue, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "case.yaml")) {
      names.push_back(e.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

/// Builds once per binary (cached under ::testing::TempDir(), since gtest_discover_tests runs
/// each case in its own process): the Andorra sample bundle and, when asked, a mission on it.
fs::path sampleOutput(const std::string& what) {
  const fs::path cache = sharedOutput("badinput-" + what, [&what](const fs::path& work) {
    const fs::path samples = fs::path(DEROA_SAMPLES) / "andorra";
    std::vector<std::string> argv{DEROA_BINARY, "--quiet"};
    if (what == "bundle") {
      argv.insert(argv.end(), {"map", "build", (samples / "region.yaml").string(), "--out",
                               (work / "andorra.map").string()});
    } else {
      argv.insert(argv.end(),
                  {"plan", "--map", sampleOutput("bundle").string(), "--mission",
                   (samples / "mission.yaml").string(), "--out", (work / "mission").string()});
    }
    const RunResult r = runCommand(argv, work);
    if (r.exit_code != 0)
      ADD_FAILURE() << "preparing the sample " << what << " failed: " << describe(r);
    return r.exit_code == 0;
  });
  return cache / (what == "bundle" ? "andorra.map" : "mission");
}

/// Every entry under `root` (relative path → file bytes, "<dir>", "<fifo>" or "<link to
/// target>"); links are not followed (they may loop or lead to /dev/zero).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> entries;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = it->path().lexically_relative(root).string();
    const fs::file_type type = it->symlink_status().type();
    entries[rel] = type == fs::file_type::symlink
                       ? "<link to " + fs::read_symlink(it->path()).string() + ">"
                   : type == fs::file_type::directory ? std::string("<dir>")
                   : type == fs::file_type::fifo      ? std::string("<fifo>")
                                                      : readFile(it->path());
  }
  return entries;
}

/// The setup's links, FIFOs and empty folders, made in the case copy.
void makeSpecialFiles(const CaseSetup& setup, const fs::path& work) {
  for (const auto& [name, target] : setup.symlinks) fs::create_symlink(target, work / name);
  for (const auto& name : setup.fifos) {
    ASSERT_EQ(::mkfifo((work / name).c_str(), 0644), 0) << name << ": " << std::strerror(errno);
  }
  for (const auto& name : setup.folders) fs::create_directory(work / name);
}

/// True when a file can be created in `dir` (then removed again).
bool writable(const fs::path& dir) {
  const fs::path probe = dir / ".probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

/// A tmpfs mounted on a folder for the lifetime of the object.
class TmpfsMount {
 public:
  TmpfsMount() = default;
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  ~TmpfsMount() {
    if (!dir_.empty()) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  /// Mounts; on failure returns the system error text.
  std::optional<std::string> mount(const fs::path& dir, long size_kb, bool read_only) {
    const std::string options = "size=" + std::to_string(size_kb) + "k";
    if (::mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, options.c_str()) != 0) {
      return std::string(std::strerror(errno));
    }
    dir_ = dir;
    return std::nullopt;
  }

 private:
  fs::path dir_;
};

class BadInputCatalogue : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInputCatalogue, FailsCleanly) {
  const BadCase c = loadCase(kCatalogue / GetParam());
  SCOPED_TRACE(c.name + ": " + c.what);
  TempDir scratch;  // the case copy, the output location; all checked for leftovers
  TempDir capture;  // stdout and stderr of the run, outside the checked folder
  const fs::path work = scratch / "case";
  fs::copy(kCatalogue / c.name, work, fs::copy_options::recursive);
  fs::remove(work / "case.yaml");
  ASSERT_NO_FATAL_FAILURE(makeSpecialFiles(c.setup, work));

  fs::path out_parent = scratch.path();
  TmpfsMount mounted;  // declared after scratch: unmounted before scratch is removed
  if (c.setup.tmpfs_kb) {
    out_parent = scratch / "disk";
    fs::create_directory(out_parent);
    if (auto problem = mounted.mount(out_parent, *c.setup.tmpfs_kb, false)) {
      GTEST_SKIP() << "needs a " << *c.setup.tmpfs_kb << " KB tmpfs (root and permission to "
                   << "mount), mount failed: " << *problem;
    }
  }
  struct PermissionGuard {
    fs::path dir;
    ~PermissionGuard() {
      std::error_code ec;
      if (!dir.empty()) fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    }
  } guard;
  if (c.setup.read_only_output) {
    out_parent = scratch / "read-only";
    fs::create_directory(out_parent);
    fs::permissions(out_parent, fs::perms::owner_read | fs::perms::owner_exec |
                                    fs::perms::group_read | fs::perms::group_exec);
    guard.dir = out_parent;
    if (writable(out_parent)) {
      // Root ignores the mode bits: make the folder a read-only mount instead.
      if (auto problem = mounted.mount(out_parent, 16, true)) {
        GTEST_SKIP() << "cannot make a read-only folder: running as root, so chmod does not "
                     << "stop writes, and mounting a read-only tmpfs failed: " << *problem;
      }
      if (writable(out_parent)) GTEST_SKIP() << "a read-only tmpfs is still writable here";
    }
  }

  const fs::path target = out_parent / "out";
  if (c.setup.previous_output) {
    // deroa replaces only folders it wrote itself: they hold the file it names its outputs by.
    fs::create_directory(target);
    writeFile(target / "previous.txt", "the previous output, which a failed run must keep\n");
    const std::string kind = c.command.size() > 1 ? c.command[1] : "";
    const char* marker = kind == "map"          ? "manifest.json"
                         : kind == "plan"       ? "mission.json"
                         : kind == "update"     ? "mission.json"
                         : kind == "fly"        ? "flown.geojson"
                         : kind == "experiment" ? "runs.csv"
                                                : nullptr;
    if (marker != nullptr) writeFile(target / marker, "{}\n");
  }
  if (c.setup.unrelated_output) {
    fs::create_directory(target);
    writeFile(target / "notes.txt", "a user's file that deroa must not delete\n");
  }

  auto expand = [&](std::string s) {
    s = replaceAll(s, "{deroa}", DEROA_BINARY);
    s = replaceAll(s, "{case}", work.string());
    s = replaceAll(s, "{out}", target.string());
    s = replaceAll(s, "{samples}", DEROA_SAMPLES);
    if (s.find("{bundle}") != std::string::npos) {
      s = replaceAll(s, "{bundle}", sampleOutput("bundle").string());
    }
    if (s.find("{mission}") != std::string::npos) {
      s = replaceAll(s, "{mission}", sampleOutput("mission").string());
    }
    return s;
  };
  std::vector<std::string> argv;
  for (const auto& a : c.command) argv.push_back(expand(a));
  ASSERT_FALSE(argv.empty());
  ASSERT_EQ(argv[0], DEROA_BINARY) << "a case runs the deroa binary: command[0] = \"{deroa}\"";

  const auto before = snapshot(scratch.path());
  std::optional<rlim_t> fsize;
  if (c.setup.file_size_limit_kb) fsize = static_cast<rlim_t>(*c.setup.file_size_limit_kb) * 1024;
  const RunResult r = runCommand(argv, capture.path(), {work, fsize});

  EXPECT_EQ(r.exit_code, c.exit_code) << describe(r);
  const auto lines = splitLines(r.err);
  if (c.exit_code == 1) {
    ASSERT_EQ(lines.size(), 1u) << "stderr must be one line\n" << describe(r);
    EXPECT_EQ(lines[0].rfind("deroa: error: ", 0), 0u) << lines[0];
  }
  for (const auto& word : c.stderr_words) {
    const std::string w = expand(word);
    EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' not in stderr: " << r.err;
  }
  // Nothing new anywhere under the scratch folder (no output, no temporary), inputs and a
  // previous output unchanged.
  const auto after = snapshot(scratch.path());
  for (const auto& [path, bytes] : after) {
    const auto was = before.find(path);
    if (was == before.end()) {
      ADD_FAILURE() << "left behind: " << path;
    } else if (was->second != bytes) {
      ADD_FAILURE() << "changed: " << path;
    }
  }
  for (const auto& [path, bytes] : before) {
    if (after.count(path) == 0) ADD_FAILURE() << "removed: " << path;
  }
  for (const char* shared : {"bundle", "mission"}) {
    const bool used = std::any_of(c.command.begin(), c.command.end(), [&](const std::string& a) {
      return a.find(std::string("{") + shared + "}") != std::string::npos;
    });
    if (used) {
      const fs::path p = sampleOutput(shared);
      EXPECT_TRUE(tmpSiblings(p).empty()) << "a temporary was left beside " << p;
    }
  }
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputCatalogue, ::testing::ValuesIn(caseNames()), testName);

TEST(BadInputCatalogueList, HoldsTheCasesTheIssueAsksFor) {
  EXPECT_GE(caseNames().size(), 25u) << "tests/data/bad/ lost cases";
}

}  // namespace
}  // namespace deroa::test
