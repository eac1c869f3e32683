// A batch's output file, written so that a batch killed at any moment leaves either no file or
// the whole file under its name, and never a partial or temporary one: the bytes go to an
// unnamed file (O_TMPFILE) in the target's folder, which is linked to its name once complete.
#pragma once

#include <string>

namespace shadelab {

// The prefix of a temporary sibling of path: "<path>.tmp." then six letters or digits, the
// names writeOutputFile's temp+rename leaves behind when killed (the fallback without O_TMPFILE,
// and the moment of replacing an existing file).
std::string temporarySiblingPrefix(const std::string& path);
// Whether name (a file name in the folder of path) is such a sibling of path.
bool isTemporarySibling(const std::string& path, const std::string& name);

class PendingOutput {
public:
    // path's folder must exist. Throws Error(Output) naming path when nothing can be created.
    explicit PendingOutput(std::string path);
    ~PendingOutput();
    PendingOutput(const PendingOutput&) = delete;
    PendingOutput& operator=(const PendingOutput&) = delete;

    // Where a writer (writeOutputFile) puts the bytes: the unnamed file's descriptor through
    // /proc/self/fd (written in place), or path itself where the file system has no O_TMPFILE.
    const std::string& writePath() const { return writePath_; }
    // Gives the written file its name, replacing a file already there (atomically: linked to a
    // temporary sibling, then renamed over it). Throws Error(Output) naming path.
    void commit();
    // The message of an error that names writePath(), naming path instead.
    std::string renamed(const std::string& message) const;

private:
    std::string path_, writePath_;
    int fd_ = -1;
};

}  // namespace shadelab
