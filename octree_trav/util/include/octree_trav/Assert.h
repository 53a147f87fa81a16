#pragma once

#include <cstdio>
#include <cstdlib>

/// Broken invariants (programmer errors), never input values: abort with file:line.
#define OCTOTRAV_ASSERT(cond, msg)                                                                \
  do {                                                                                            \
    if (!(cond)) {                                                                                \
      std::fprintf(stderr, "%s:%d: assertion '%s' failed: %s\n", __FILE__, __LINE__, #cond, msg); \
      std::abort();                                                                               \
    }                                                                                             \
  } while (0)
