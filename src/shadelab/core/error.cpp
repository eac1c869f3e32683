// Message formatting for error.h.
#include "shadelab/core/error.h"

namespace shadelab {

std::string locate(const std::string& path, long line, const std::string& message) {
    if (line <= 0) return path + ": " + message;
    return path + ":" + std::to_string(line) + ": " + message;
}

}  // namespace shadelab
