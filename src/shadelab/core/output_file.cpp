// The output-file writer of output_file.h: standard output, links, special files and the atomic
// replacement of regular files.
#include "shadelab/core/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "shadelab/core/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void failOutput(const std::string& path, const std::string& why) {
    const std::string name = path == kStandardOutputPath ? "standard output" : path;
    throw Error(ErrorKind::Output, name + ": cannot write: " + why);
}

// Writes every piece to fd; on failure returns the errno, else 0.
int writePieces(int fd, const std::vector<OutputPiece>& pieces) {
    for (const OutputPiece& piece : pieces) {
        const char* p = static_cast<const char*>(piece.data);
        std::size_t left = piece.size;
        while (left > 0) {
            ssize_t n = ::write(fd, p, left);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) return errno;
            if (n == 0) return EIO;
            p += n;
            left -= static_cast<std::size_t>(n);
        }
    }
    return 0;
}

// A FIFO, a terminal, another device, or a descriptor of this process (/dev/stdout redirected to
// a file, which is then truncated as the shell's `>` would): opened through the links and
// written as it is; no temporary file can stand in for them. (FIFOs and devices ignore O_TRUNC.)
void writeInPlace(const std::string& path, const std::vector<OutputPiece>& pieces) {
    int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) failOutput(path, std::strerror(errno));
    int err = writePieces(fd, pieces);
    if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
    if (err != 0) failOutput(path, std::strerror(err));
}

struct LinkTarget {
    std::string path;      // the last link's target, or path itself
    bool viaProc = false;  // a link on the way is in /proc: a descriptor, not a file name
};

// Follows path's symbolic links one by one (the last component's too, even when its target does
// not exist yet), as the kernel would, giving up after 40 (ELOOP).
LinkTarget followLinks(const std::string& path) {
    fs::path current = path;
    bool viaProc = false;
    for (int links = 0; links < 40; ++links) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(current, ec)) || ec) break;
        fs::path target = fs::read_symlink(current, ec);
        if (ec) break;
        // The link's folder with its own links followed: /dev/fd/1 is /proc/self/fd/1.
        const std::string folder = fs::weakly_canonical(fs::absolute(current).parent_path(), ec);
        if (!ec && folder.rfind("/proc/", 0) == 0) viaProc = true;
        current = target.is_absolute() ? target : current.parent_path() / target;
    }
    return {current.string(), viaProc};
}

// Whether a path is written in place: an existing file that is not a regular file or a folder
// (after links), or a descriptor of this process reached through /proc.
bool isStream(const struct stat* existing, const LinkTarget& target) {
    return (existing && !S_ISREG(existing->st_mode) && !S_ISDIR(existing->st_mode)) ||
           target.viaProc;
}

// A regular file (target is the link-free path; shown is the path the user gave): a temporary
// file beside the target, renamed over it.
void replaceAtomically(const std::string& shown, const std::string& target,
                       const struct stat* existing, const std::vector<OutputPiece>& pieces) {
    std::string temp = target + ".tmp.XXXXXX";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    int fd = mkstemp(name.data());
    if (fd < 0) failOutput(shown, std::strerror(errno));
    int err = writePieces(fd, pieces);
    // mkstemp creates the file 0600: give it the mode of the file it replaces, or the usual mode
    // of a new file. The owner too, where the permissions allow (as root they do).
    mode_t mode = 0;
    if (existing) {
        mode = existing->st_mode & 07777;
        if (existing->st_uid != ::geteuid() || existing->st_gid != ::getegid())
            (void)!::fchown(fd, existing->st_uid, existing->st_gid);
    } else {
        mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (err == 0 && ::fchmod(fd, mode) != 0) err = errno;
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err == 0 && std::rename(name.data(), target.c_str()) != 0) err = errno;
    if (err != 0) {
        std::remove(name.data());
        failOutput(shown, std::strerror(err));
    }
}

}  // namespace

void writeOutputFile(const std::string& path, const std::vector<OutputPiece>& pieces) {
    if (path == kStandardOutputPath) {
        int err = writePieces(STDOUT_FILENO, pieces);
        if (err != 0) failOutput(path, std::strerror(err));
        return;
    }
    // stat follows every link, /proc's descriptor links too (their readlink text, such as
    // "pipe:[1234]", is no path).
    struct stat info {};
    const bool exists = ::stat(path.c_str(), &info) == 0;
    if (!exists && errno != ENOENT) failOutput(path, std::strerror(errno));
    if (exists && S_ISDIR(info.st_mode)) failOutput(path, "it is a folder");
    const LinkTarget target = followLinks(path);
    if (isStream(exists ? &info : nullptr, target)) {
        writeInPlace(path, pieces);
    } else {
        replaceAtomically(path, target.path, exists ? &info : nullptr, pieces);
    }
}

bool isStreamOutput(const std::string& path) {
    if (path == kStandardOutputPath) return true;
    struct stat info {};
    const bool exists = ::stat(path.c_str(), &info) == 0;
    return isStream(exists ? &info : nullptr, followLinks(path));
}

}  // namespace shadelab
