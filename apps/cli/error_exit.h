// How the `shadelab` command ends when something goes wrong: the exit codes of the README and
// the one line (two for a usage error) it prints. Kept apart from main() so that a test can
// check every code, including the internal error that no input should be able to cause.
#pragma once

#include <ostream>

#include "shadelab/core/error.h"

namespace shadelab {

// 0 success, 1 internal error, 2 usage error, 3 unreadable or invalid input, 4 the output could
// not be written, 5 a request over a stated limit (or out of memory).
constexpr int kExitInternal = 1;
int exitCodeFor(ErrorKind kind);

// To be called inside a catch block: prints the message for the exception being handled to err
// and returns the exit code. A shadelab::Error is "shadelab: error: MESSAGE" (plus a pointer to
// --help for usage errors), std::bad_alloc is out of memory (5), anything else is an internal
// error (1).
int reportCurrentException(std::ostream& err);

}  // namespace shadelab
