#pragma once
/// The one way the toolkit writes a file: into a temporary file in the same folder, flushed
/// and closed, then renamed over the target. A failed or interrupted run leaves the previous
/// file intact or no file, never a truncated one. Header-only so every module can use it.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <string_view>

#include "core/file_guard.hpp"
#include "core/input_error.hpp"

namespace blue {

/// Checks that `dir` exists and is a writable folder; throws InputError naming it otherwise
/// ("--out review/: is a file, not a folder"). With `create`, makes missing folders first.
inline void require_writable_dir(const std::filesystem::path& dir, std::string_view what,
                                 bool create = false) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path d = dir.empty() ? fs::path(".") : dir;
  if (create && !fs::exists(d, ec)) fs::create_directories(d, ec);
  if (!fs::exists(d, ec))
    throw InputError(std::string(what) + " " + d.string() + ": folder does not exist");
  if (!fs::is_directory(d, ec))
    throw InputError(std::string(what) + " " + d.string() + ": is a file, not a folder");
  if (::access(d.c_str(), W_OK) != 0)
    throw InputError(std::string(what) + " " + d.string() + ": folder is not writable");
}

/// Writes `path` atomically: `write` fills a stream opened on a temporary file next to
/// `path` (binary mode); on success the file is flushed, fsync'ed and renamed into place.
/// If `write` throws, the temporary file is removed and the exception propagates.
/// Throws InputError if the folder does not exist or is not writable, and, before anything is
/// written, when `path` is not a regular file or absent (file_guard.hpp's output_target: a
/// device node, FIFO, directory or symbolic link is never replaced; a path the user named is
/// resolved first with output_target(path, Symlinks::write_through) to write through a link).
inline void write_file_atomically(const std::filesystem::path& path,
                                  const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  (void)output_target(path, Symlinks::refuse);
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  require_writable_dir(dir, "output folder");
  std::random_device rd;
  const fs::path tmp =
      dir / (".tmp-" + path.filename().string() + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(rd() % 1000000u));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(path.string() + ": cannot open for writing: " + std::strerror(errno));
      write(out);
      out.flush();
      if (!out) throw InputError(path.string() + ": write failed: " + std::strerror(errno));
    }
    if (FILE* f = std::fopen(tmp.c_str(), "rb")) {  // make the data durable before the rename
      ::fsync(fileno(f));
      std::fclose(f);
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw InputError(path.string() + ": cannot rename into place: " + ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

/// Text convenience over write_file_atomically.
inline void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_file_atomically(path, [&](std::ostream& o) { o.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

}  // namespace blue
