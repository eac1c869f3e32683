// Writing an output file the way a user expects of a path on the command line: "-" is standard
// output; a symbolic link is followed and its target written; a FIFO, a terminal or another
// device is written to in place, never replaced; a regular file (new or existing) is replaced
// atomically, so that a failed or interrupted run leaves any earlier file intact. Every writer of
// the project (images, meshes, scenes, the gallery) writes through writeOutputFile.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab {

// "-" as an output path: standard output.
inline constexpr const char* kStandardOutputPath = "-";

struct OutputPiece {
    const void* data;
    std::size_t size;
};

// Writes the pieces in order to path. A stream (isStreamOutput) is opened and written as it is.
// A regular file is written to a temporary file in the folder of the file itself (the link's
// target for a symbolic link), which takes the mode of the file it replaces (a new file: 0666
// less the umask) and is renamed over it once complete.
// Throws Error(Output) naming the path ("standard output" for "-") on failure.
void writeOutputFile(const std::string& path, const std::vector<OutputPiece>& pieces);

inline void writeOutputFile(const std::string& path, const void* data, std::size_t size) {
    writeOutputFile(path, {{data, size}});
}

// Whether path is written as a stream, in place rather than replaced: "-", an existing FIFO,
// device or socket (after links), or a descriptor of this process reached through /proc
// (/dev/stdout, /dev/fd/N), whatever it is open on.
bool isStreamOutput(const std::string& path);

}  // namespace shadelab
