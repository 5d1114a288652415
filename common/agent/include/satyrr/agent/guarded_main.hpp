#pragma once
// The outermost frame of both agents' mains: whatever escapes set-up or the run (including
// std::bad_alloc, an exception from a library, or something that is not a std::exception)
// ends the process with kExitRuntimeError and one line on stderr naming it, never with
// std::terminate's abort (exit 134, no message). The body maps its own config errors to
// kExitConfigError before this sees them.
#include <cstdio>
#include <exception>
#include <new>

#include "satyrr/agent/process.hpp"

namespace satyrr::agent {

template <class Body>
int guarded_main(const char* name, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    // No allocation here: the message is a literal, stderr is unbuffered.
    std::fprintf(stderr, "%s: out of memory during set-up (std::bad_alloc); nothing is running\n",
                 name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: unknown exception (not a std::exception)\n", name);
  }
  return kExitRuntimeError;
}

}  // namespace satyrr::agent
