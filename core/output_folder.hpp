#pragma once
/// An output folder (`blue check --out DIR`, `blue size --out DIR`, ...) as one set: every file
/// of a run is written into a fresh staging folder beside DIR, and the staging folder is then
/// swapped with DIR in one step (renameat2 RENAME_EXCHANGE; a plain rename when DIR is new).
/// A run killed at any moment leaves DIR holding either the previous complete set or the new
/// complete set, never a mix, and no temporary file inside DIR.
///
///   beside DIR:  .DIR.blue-lock           lock file (flock): a second run on DIR is refused
///                .DIR.blue-tmp-<pid>-<n>  staging folder; after the swap it holds the old set,
///                                         which is then removed. Left by a killed run, it is
///                                         removed by the next run on DIR (under the lock).
///   inside DIR:  .blue-outputs-<command>  manifest: the names this command's run wrote
///
/// Entries of DIR that this run does not write are carried into the new set (hard links, or
/// copies where links fail), so the swap never drops them: a design file kept beside its
/// report, `blue diff --out` files beside `blue check --out` files. Only two kinds are not
/// carried: the names the previous manifest of the same command lists (outputs of the same
/// command that this run no longer writes) and the `.tmp-*` files of the earlier per-file
/// writer. DIR may not be the current
/// folder (it is replaced as a whole) nor a folder without a parent.
/// Header-only so that every module can use it.
#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "core/utf8.hpp"

namespace blue {

class OutputFolder {
 public:
  /// Locks `dir` (refused with InputError when another run holds the lock), removes stale
  /// staging folders of earlier killed runs and creates a fresh, empty staging folder.
  /// `flag` names the option in messages ("--out"), `command` the writer ("check", "size"):
  /// the manifest is `.blue-outputs-<command>`. Throws InputError when `dir` is a file,
  /// the current folder, or its parent is not a writable folder.
  OutputFolder(const std::filesystem::path& dir, std::string flag, const std::string& command)
      : flag_(std::move(flag)), manifest_(".blue-outputs-" + command) {
    namespace fs = std::filesystem;
    shown_ = flag_ + " " + printable_text(dir.string());
    std::error_code ec;
    fs::path abs = fs::absolute(dir.empty() ? fs::path(".") : dir, ec).lexically_normal();
    if (!abs.has_filename()) abs = abs.parent_path();  // "review/" -> "review"
    // A link to a folder: the folder it names is replaced, the link stays.
    fs::path real = fs::weakly_canonical(abs, ec);
    if (ec) real = abs;
    target_ = real;
    if (!target_.has_parent_path() || target_ == target_.root_path())
      throw InputError(shown_ + ": the root folder cannot be an output folder");
    if (fs::equivalent(target_, fs::current_path(), ec))
      throw InputError(shown_ + ": is the current folder; an output folder is replaced as one set, so name it "
                                "from its parent (cd ..; " + flag_ + " " + target_.filename().string() + ")");
    struct stat st {};
    if (::stat(target_.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
      throw InputError(shown_ + ": is a file, not a folder");
    parent_ = target_.parent_path();
    fs::create_directories(parent_, ec);
    if (!fs::is_directory(parent_, ec)) throw InputError(shown_ + ": its parent folder " + parent_.string() + " does not exist");
    if (::access(parent_.c_str(), W_OK) != 0)
      throw InputError(shown_ + ": its parent folder " + parent_.string() +
                       " is not writable (the new set is written beside the folder, then swapped in)");
    lock();
    remove_stale_staging();
    std::random_device rd;
    staging_ = parent_ / (prefix() + "tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rd() % 1000000000u));
    if (!fs::create_directory(staging_, ec) || ec)
      throw InputError(shown_ + ": cannot create the staging folder " + staging_.string() + ": " + ec.message());
  }

  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Removes the staging folder of a run that did not commit, and releases the lock.
  ~OutputFolder() {
    std::error_code ec;
    if (!staging_.empty()) std::filesystem::remove_all(staging_, ec);
    if (lock_fd_ >= 0) {
      ::unlink(lock_path_.c_str());  // while still holding it: a waiting run re-checks the inode
      ::close(lock_fd_);
    }
  }

  /// The folder to write this run's files into.
  const std::filesystem::path& staging() const { return staging_; }
  /// The output folder as resolved (absolute, links followed).
  const std::filesystem::path& target() const { return target_; }

  /// Makes the staging folder the output folder: carries the entries of the old folder that no
  /// run of blue wrote, writes the manifest (every name of the new set), swaps, and removes the
  /// old set. Throws InputError when the swap fails (the old folder is then left as it was).
  void commit() {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<std::string> ours;
    for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
      ours.push_back(it->path().filename().string());
    std::sort(ours.begin(), ours.end());
    const std::set<std::string> ours_set(ours.begin(), ours.end());
    // 1) Entries of the old set that blue did not write are carried over.
    struct stat st {};
    const bool exists = ::lstat(target_.c_str(), &st) == 0;
    if (exists) {
      // The folder keeps its permissions (the staging folder was made with the umask's).
      fs::permissions(staging_, fs::status(target_, ec).permissions(), ec);
      const std::set<std::string> previous = manifest_names(target_ / manifest_);
      for (fs::directory_iterator it(target_, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name == manifest_ || ours_set.count(name) || previous.count(name) || name.rfind(".tmp-", 0) == 0) continue;
        carry(it->path(), staging_ / name);
      }
    }
    // 2) The manifest, last: the names of the complete new set.
    {
      std::ofstream m(staging_ / manifest_, std::ios::binary | std::ios::trunc);
      m << "# the files one run of blue " << manifest_.substr(14) << " wrote into this folder\n";
      for (const std::string& n : ours) m << n << '\n';
      m.flush();
      if (!m) throw InputError(shown_ + ": cannot write the manifest: " + std::strerror(errno));
    }
    sync_folder(staging_);
    // 3) The swap: one step.
    if (exists) {
      if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
        const int err = errno;
        if (err != EINVAL && err != ENOSYS) throw InputError(shown_ + ": cannot swap the new set in: " + std::strerror(err));
        // A file system without the exchange: two renames (a kill between them leaves the
        // folder absent and the old set beside it, removed by the next run).
        const fs::path old = parent_ / (prefix() + "tmp-old-" + std::to_string(::getpid()));
        if (::rename(target_.c_str(), old.c_str()) != 0 || ::rename(staging_.c_str(), target_.c_str()) != 0)
          throw InputError(shown_ + ": cannot move the new set into place: " + std::strerror(errno));
        staging_ = old;
      }
    } else if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      throw InputError(shown_ + ": cannot move the new set into place: " + std::strerror(errno));
    }
    sync_folder(parent_);
    // 4) The staging name now holds the old set (or nothing): removed.
    fs::remove_all(staging_, ec);
    staging_.clear();
  }

  /// Names listed in a manifest file (empty when there is none).
  static std::set<std::string> manifest_names(const std::filesystem::path& manifest) {
    std::set<std::string> out;
    std::ifstream in(manifest, std::ios::binary);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') out.insert(line);
    return out;
  }

 private:
  // ".review.blue-" for the folder review: every name beside it that belongs to blue.
  std::string prefix() const { return "." + target_.filename().string() + ".blue-"; }

  // flock on the lock file beside the folder; refused at once when another run holds it.
  void lock() {
    lock_path_ = parent_ / (prefix() + "lock");
    for (int attempt = 0; attempt < 10; ++attempt) {
      const int fd = ::open(lock_path_.c_str(), O_CREAT | O_RDWR | O_CLOEXEC | O_NOFOLLOW, 0644);
      if (fd < 0)
        throw InputError(shown_ + ": cannot create the lock file " + lock_path_.string() + ": " + std::strerror(errno));
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd);
        if (err == EWOULDBLOCK)
          throw InputError(shown_ + ": another blue run is writing this folder (lock file " + lock_path_.string() +
                           " is held); wait for it to finish or choose another folder");
        throw InputError(shown_ + ": cannot lock " + lock_path_.string() + ": " + std::strerror(err));
      }
      // The file may have been unlinked by the run that held it before we locked it: retry.
      struct stat a {}, b {};
      if (::fstat(fd, &a) == 0 && ::stat(lock_path_.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) {
        lock_fd_ = fd;
        return;
      }
      ::close(fd);
    }
    throw InputError(shown_ + ": cannot lock " + lock_path_.string() + " (it keeps being replaced)");
  }

  // Staging folders of killed runs (no live run can own one: we hold the lock).
  void remove_stale_staging() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const std::string p = prefix() + "tmp-";
    std::vector<fs::path> stale;
    for (fs::directory_iterator it(parent_, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename().string().rfind(p, 0) == 0) stale.push_back(it->path());
    for (const fs::path& s : stale) fs::remove_all(s, ec);
  }

  // A hard link of a file (or a folder's files) into the new set; a copy where links fail.
  static void carry(const std::filesystem::path& from, const std::filesystem::path& to) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto base = fs::copy_options::recursive | fs::copy_options::copy_symlinks;
    fs::copy(from, to, base | fs::copy_options::create_hard_links, ec);
    if (!ec) return;
    fs::remove_all(to, ec);
    ec.clear();
    fs::copy(from, to, base, ec);
    if (ec) throw InputError("cannot carry " + from.string() + " into the new output set: " + ec.message());
  }

  static void sync_folder(const std::filesystem::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
  }

  std::string flag_, manifest_, shown_;
  std::filesystem::path target_, parent_, staging_, lock_path_;
  int lock_fd_ = -1;
};

}  // namespace blue
