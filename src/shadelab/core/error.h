// Errors that reach the user. Each carries a one-line message that already names where the
// problem is (file and line, byte offset, or option), and a category that picks the exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace shadelab {

enum class ErrorKind {
    Usage,   // bad command line: exit 2
    Input,   // unreadable or invalid mesh, scene or other input file: exit 3
    Output,  // the output could not be written: exit 4
    Limit,   // a request beyond a stated limit (image size, counts): exit 5
};

class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    ErrorKind kind() const { return kind_; }

private:
    ErrorKind kind_;
};

// "path:line: message" (line 0 omits the line).
std::string locate(const std::string& path, long line, const std::string& message);

[[noreturn]] inline void throwInputError(const std::string& message) {
    throw Error(ErrorKind::Input, message);
}

}  // namespace shadelab
