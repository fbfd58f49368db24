#pragma once
/// What a path is, checked before the toolkit reads or writes it, so that a FIFO never hangs
/// a reader, /dev/zero is never read to the end, and a device node, FIFO or symbolic link is
/// never replaced by a regular file. Header-only so every module can use it.
///
/// Reading (require_input_file): the path, after following symbolic links, must be a regular
/// file no larger than the reader's limit; a directory, FIFO, device or socket is refused
/// before it is opened, a symbolic-link loop and a dangling link are named as such.
///
/// Writing (output_target), the rule:
///   - absent (in an existing folder) or a regular file: written (temporary file + rename);
///   - a symbolic link, when the caller passes Symlinks::write_through (the path is one the
///     user named: `blue init FILE`, `migrate NEW`, `--stl`, `--stress-csv`, `export ... FILE`):
///     its final target must be a regular file; that file is replaced (temporary file beside
///     it + rename) and the link stays. A dangling link or a link loop is refused;
///   - a symbolic link otherwise (a file the program names inside an output folder): refused;
///   - anything else (directory, FIFO, character or block device, socket): refused.
/// Every refusal is an InputError naming the path and what it is (exit 2).
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>

#include "core/input_error.hpp"
#include "core/utf8.hpp"

namespace blue {

/// "a directory", "a FIFO (named pipe)", "a character device", "a block device", "a socket",
/// "a symbolic link", "a regular file" for `st.st_mode`.
inline const char* file_kind_text(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

/// "1.5 MiB" for messages about file sizes.
inline std::string mib_text(std::uint64_t bytes) {
  std::ostringstream o;
  o.precision(4);
  o << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
  return o.str();
}

/// Checks that `path` can be read as a `what` ("bench log", "mesh file", "design file") before
/// it is opened: it exists, it is (after following links) a regular file, and it holds at most
/// `max_bytes`. Returns its size in bytes. Throws InputError "<path>: cannot open <what>:
/// <reason>" ("no such file", "symbolic link loop ...", "dangling symbolic link ...", "is a
/// directory, not a regular file", "is a FIFO (named pipe), not a regular file"), or
/// "<path>: mesh file of 2048 MiB, more than the limit of 512 MiB for a mesh file".
inline std::uint64_t require_input_file(const std::string& path, std::string_view what, std::uint64_t max_bytes) {
  const std::string shown = printable_text(path);
  const auto refuse = [&](const std::string& why) {
    throw InputError(shown + ": cannot open " + std::string(what) + ": " + why);
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ELOOP) refuse("symbolic link loop (following its links never reaches a file)");
    struct stat lst {};
    if (err == ENOENT && ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
      refuse("dangling symbolic link (its target does not exist)");
    if (err == ENOENT || err == ENOTDIR) refuse("no such file");
    refuse(std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) refuse(std::string("is ") + file_kind_text(st.st_mode) + ", not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes)
    throw InputError(shown + ": " + std::string(what) + " of " + mib_text(size) + ", more than the limit of " +
                     mib_text(max_bytes) + " for a " + std::string(what) + " (checked before reading it)");
  return size;
}

/// How output_target treats a symbolic link at the target path (see the file comment).
enum class Symlinks { refuse, write_through };

/// The path a write of `path` renames its temporary file over (see the rule in the file
/// comment): `path` itself, or the final target of a symbolic link written through. Throws
/// InputError naming `path` and what it is when the rule refuses it.
inline std::filesystem::path output_target(const std::filesystem::path& path, Symlinks symlinks = Symlinks::refuse) {
  namespace fs = std::filesystem;
  const std::string shown = printable_text(path.string());
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) != 0) return path;  // absent: the folder is checked by the writer
  if (S_ISREG(lst.st_mode)) return path;
  if (S_ISLNK(lst.st_mode)) {
    if (symlinks == Symlinks::refuse)
      throw InputError(shown + ": is a symbolic link: refusing to replace it (a file the program names inside "
                               "an output folder is never written through a link); remove the link");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
      if (errno == ELOOP) throw InputError(shown + ": symbolic link loop: refusing to write it");
      throw InputError(shown + ": dangling symbolic link (its target does not exist): refusing to write it; "
                               "remove the link or create its target");
    }
    std::error_code ec;
    const fs::path target = fs::canonical(path, ec);
    if (ec) throw InputError(shown + ": cannot resolve the symbolic link: " + ec.message());
    if (!S_ISREG(st.st_mode))
      throw InputError(shown + ": is a symbolic link to " + printable_text(target.string()) + ", which is " +
                       file_kind_text(st.st_mode) + ": refusing to replace it");
    return target;
  }
  throw InputError(shown + ": is " + std::string(file_kind_text(lst.st_mode)) +
                   ", not a regular file: refusing to replace it (name a regular file or a new path)");
}

/// For an output file the user names (`blue init FILE`, `blue migrate OLD NEW`): throws
/// InputError "<flag> <path>: file exists (use --force to replace it)" when `path` (or what a
/// link there points to) exists and `force` is false. The same --force rule for every
/// subcommand: --force replaces an existing regular file, never anything else (see output_target).
inline void require_new_or_force(const std::filesystem::path& path, bool force, std::string_view flag) {
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) != 0) return;
  (void)output_target(path, Symlinks::write_through);  // what is not a regular file is refused even with --force
  if (!force)
    throw InputError(std::string(flag) + (flag.empty() ? "" : " ") + printable_text(path.string()) +
                     ": file exists (use --force to replace it)");
}

/// True when `a` and `b` name the same file (same device and inode, links followed): the file
/// system's identity, not the spelling ("a.yaml" and "./a.yaml" are the same file).
inline bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  const bool same = std::filesystem::equivalent(a, b, ec);
  return !ec && same;
}

}  // namespace blue
