// LD_PRELOAD shim for the kill test: every rename(), renameat() and renameat2() sleeps
// BLUE_SLOW_RENAME_MS milliseconds (default 0) before it is done, so that a run of `blue check
// --out` spends most of its writing time between renames, where a writer that renames file by
// file into the output folder would leave a mix of old and new files. Only slows; changes
// nothing else.
// Written as C++ for the project's C++-only build; <cstdio> is not included, as it declares
// rename() with an exception specification this definition does not repeat.
#include <dlfcn.h>
#include <stdlib.h>
#include <time.h>

extern "C" {

static void slow_down(void) {
  const char* e = getenv("BLUE_SLOW_RENAME_MS");
  const long ms = e ? atol(e) : 0;
  if (ms <= 0) return;
  struct timespec ts = {static_cast<time_t>(ms / 1000), (ms % 1000) * 1000000L};
  nanosleep(&ts, nullptr);
}

int rename(const char* from, const char* to) {
  static int (*real)(const char*, const char*) = nullptr;
  if (!real) real = reinterpret_cast<int (*)(const char*, const char*)>(dlsym(RTLD_NEXT, "rename"));
  slow_down();
  return real(from, to);
}

int renameat(int fd1, const char* from, int fd2, const char* to) {
  static int (*real)(int, const char*, int, const char*) = nullptr;
  if (!real) real = reinterpret_cast<int (*)(int, const char*, int, const char*)>(dlsym(RTLD_NEXT, "renameat"));
  slow_down();
  return real(fd1, from, fd2, to);
}

int renameat2(int fd1, const char* from, int fd2, const char* to, unsigned int flags) {
  static int (*real)(int, const char*, int, const char*, unsigned int) = nullptr;
  if (!real) real = reinterpret_cast<int (*)(int, const char*, int, const char*, unsigned int)>(dlsym(RTLD_NEXT, "renameat2"));
  slow_down();
  return real(fd1, from, fd2, to, flags);
}

}  // extern "C"
