// Atomic batch outputs (atomic_output.h).
#include "shadelab/batch/atomic_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "shadelab/core/error.h"

namespace shadelab {

namespace {

[[noreturn]] void failOutput(const std::string& path, const std::string& why) {
    throw Error(ErrorKind::Output, path + ": cannot write: " + why);
}

std::string randomSuffix() {
    static constexpr char kLetters[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    thread_local std::mt19937 engine{std::random_device{}()};
    std::uniform_int_distribution<int> pick(0, sizeof kLetters - 2);
    std::string suffix(6, ' ');
    for (char& c : suffix) c = kLetters[pick(engine)];
    return suffix;
}

}  // namespace

std::string temporarySiblingPrefix(const std::string& path) {
    return std::filesystem::path(path).filename().string() + ".tmp.";
}

bool isTemporarySibling(const std::string& path, const std::string& name) {
    std::string prefix = temporarySiblingPrefix(path);
    if (name.size() != prefix.size() + 6 || name.compare(0, prefix.size(), prefix) != 0)
        return false;
    for (std::size_t i = prefix.size(); i < name.size(); ++i)
        if (!std::isalnum(static_cast<unsigned char>(name[i]))) return false;
    return true;
}

PendingOutput::PendingOutput(std::string path) : path_(std::move(path)) {
    std::string folder = std::filesystem::path(path_).parent_path().string();
    if (folder.empty()) folder = ".";
    fd_ = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        // A file system without unnamed files: writeOutputFile's temporary sibling and rename.
        if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) {
            writePath_ = path_;
            return;
        }
        failOutput(path_, std::strerror(errno));
    }
    writePath_ = "/proc/self/fd/" + std::to_string(fd_);
}

PendingOutput::~PendingOutput() {
    if (fd_ >= 0) ::close(fd_);
}

void PendingOutput::commit() {
    if (fd_ < 0) return;  // written in place by writeOutputFile, already renamed
    // linkat(AT_EMPTY_PATH) needs a capability; following /proc's link does not.
    if (::linkat(AT_FDCWD, writePath_.c_str(), AT_FDCWD, path_.c_str(), AT_SYMLINK_FOLLOW) == 0)
        return;
    if (errno != EEXIST) failOutput(path_, std::strerror(errno));
    // A file is there (--force, or a job whose other outputs were missing): replace it whole.
    std::string folder = std::filesystem::path(path_).parent_path().string();
    for (int attempt = 0;; ++attempt) {
        std::string temp =
            (std::filesystem::path(folder) / temporarySiblingPrefix(path_)).string() +
            randomSuffix();
        if (::linkat(AT_FDCWD, writePath_.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) !=
            0) {
            if (errno == EEXIST && attempt < 100) continue;
            failOutput(path_, std::strerror(errno));
        }
        if (std::rename(temp.c_str(), path_.c_str()) != 0) {
            int error = errno;
            ::unlink(temp.c_str());
            failOutput(path_, std::strerror(error));
        }
        return;
    }
}

std::string PendingOutput::renamed(const std::string& message) const {
    if (writePath_ == path_) return message;
    std::string text = message;
    for (std::size_t at = text.find(writePath_); at != std::string::npos;
         at = text.find(writePath_, at + path_.size()))
        text.replace(at, writePath_.size(), path_);
    return text;
}

}  // namespace shadelab
