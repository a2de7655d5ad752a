// Two error channels (STYLE.md §8): user input throws InputError with what was wrong and how
// to fix it; broken invariants are programmer errors and abort with file:line.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace xstiff {

// A problem with what the user gave us: a scenario file, a model, a command-line value.
// The CLI prints what() and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure while running valid input (write error, MuJoCo error mid-run). Exit code 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace xstiff

#define XSTIFF_CHECK(cond)                                                   \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__,       \
                   __LINE__, #cond);                                         \
      std::abort();                                                          \
    }                                                                        \
  } while (0)
