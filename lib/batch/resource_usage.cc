#include "batch/resource_usage.h"

#include <dirent.h>
#include <malloc.h>

#include <cstdio>
#include <cstring>

namespace xstiff {
namespace {

// The KiB value of a "Name:   1234 kB" line of /proc/self/status, -1 if absent.
long StatusKib(const char* text, const char* name) {
  const char* line = std::strstr(text, name);
  if (!line) return -1;
  long value = -1;
  return std::sscanf(line + std::strlen(name), " %ld", &value) == 1 ? value : -1;
}

int CountOpenFds() {
  DIR* dir = opendir("/proc/self/fd");
  if (!dir) return -1;
  int count = 0;
  while (const dirent* entry = readdir(dir)) {
    if (entry->d_name[0] != '.') ++count;
  }
  const int own = dirfd(dir);
  closedir(dir);
  return own >= 0 ? count - 1 : count;  // the stream reading the folder lists itself
}

int CountMappings() {
  FILE* f = std::fopen("/proc/self/maps", "r");
  if (!f) return -1;
  int lines = 0;
  for (int c; (c = std::fgetc(f)) != EOF;) lines += c == '\n';
  std::fclose(f);
  return lines;
}

}  // namespace

ProcessResources ReadProcessResources() {
  ProcessResources r;
  // plain stdio into a fixed buffer: no allocation that would itself move the numbers
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char text[8192];
    const size_t n = std::fread(text, 1, sizeof(text) - 1, f);
    std::fclose(f);
    text[n] = '\0';
    r.rss_kib = StatusKib(text, "VmRSS:");
    r.hwm_kib = StatusKib(text, "VmHWM:");
  }
  const struct mallinfo2 heap = mallinfo2();
  r.heap_kib = static_cast<long>((heap.uordblks + heap.hblkhd) / 1024);
  r.mappings = CountMappings();
  r.open_fds = CountOpenFds();
  return r;
}

void ReleaseFreeHeap() { malloc_trim(0); }

}  // namespace xstiff
