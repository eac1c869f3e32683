// Exit codes and error messages of the `shadelab` command (error_exit.h).
#include "cli/error_exit.h"

#include <exception>
#include <new>

namespace shadelab {

int exitCodeFor(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::Usage:
            return 2;
        case ErrorKind::Input:
            return 3;
        case ErrorKind::Output:
            return 4;
        case ErrorKind::Limit:
            return 5;
    }
    return kExitInternal;
}

int reportCurrentException(std::ostream& err) {
    try {
        throw;
    } catch (const Error& e) {
        err << "shadelab: error: " << e.what() << "\n";
        if (e.kind() == ErrorKind::Usage) err << "Run 'shadelab render --help' for usage.\n";
        return exitCodeFor(e.kind());
    } catch (const std::bad_alloc&) {
        err << "shadelab: error: out of memory\n";
        return exitCodeFor(ErrorKind::Limit);
    } catch (const std::exception& e) {
        err << "shadelab: internal error: " << e.what() << "\n";
        return kExitInternal;
    } catch (...) {
        err << "shadelab: internal error: an unknown exception\n";
        return kExitInternal;
    }
}

}  // namespace shadelab
