// loadMesh: primitive specs, reading a file into memory, choosing the reader by extension, and
// the checks every mesh passes before the renderer sees it.
#include "shadelab/mesh/mesh_loader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string_view>

#include "shadelab/core/error.h"
#include "shadelab/mesh/obj_reader.h"
#include "shadelab/mesh/off_reader.h"
#include "shadelab/mesh/ply_reader.h"
#include "shadelab/mesh/primitives.h"
#include "shadelab/mesh/reader_support.h"
#include "shadelab/mesh/stl_reader.h"

namespace shadelab {

namespace {

// Room for kMaxMeshVertices and kMaxMeshTriangles in any supported format (OBJ text being the
// largest); beyond it the file cannot be a valid mesh, and a pipe that never ends stops here.
constexpr std::uint64_t kMaxMeshFileBytes = 8ull << 30;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throwInputError(locate(path, 0, message));
}

// Closes the descriptor on every path out, exceptions included.
struct FileDescriptor {
    int fd;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

std::string extensionOf(const std::string& path) {
    std::size_t slash = path.find_last_of('/');
    std::size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
    std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || dot < nameStart) return {};
    std::string extension = path.substr(dot);
    for (char& c : extension) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return extension;
}

// Memory for a file's bytes: the file itself mapped read-only, or an anonymous mapping, not
// zero-filled byte by byte as a std::string would be, and faulted in cheaply. Page faults, not
// parsing, dominate reading a large mesh on a virtual machine.
class FileBuffer {
public:
    explicit FileBuffer(std::size_t capacity) { allocate(capacity); }
    ~FileBuffer() { release(); }
    FileBuffer(const FileBuffer&) = delete;
    FileBuffer& operator=(const FileBuffer&) = delete;

    // The first size bytes of the open file fd, mapped; nullptr if the file system cannot map
    // it (the caller then reads it).
    static std::unique_ptr<FileBuffer> map(int fd, std::size_t size) {
        // Preferred to read() for a regular file because the bytes are then the page cache's
        // own pages: reading copies them into fresh anonymous memory, whose first touch costs a
        // fault per 4 KiB page. MAP_POPULATE maps every page now, in one call, instead of one
        // fault per page as the parser reaches it.
        // Known and accepted: a file truncated by another process while it is read ends the
        // process with SIGBUS, as it does for every program that maps its input.
        void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (p == MAP_FAILED) return nullptr;
        std::unique_ptr<FileBuffer> buffer(new FileBuffer());
        buffer->data_ = static_cast<char*>(p);
        buffer->capacity_ = size;
        buffer->size = size;
        return buffer;
    }

    char* data() { return data_; }
    std::size_t capacity() const { return capacity_; }
    std::size_t size = 0;

    void grow(std::size_t capacity) {
        char* old = data_;
        std::size_t oldCapacity = capacity_;
        allocate(capacity);
        std::memcpy(data_, old, size);
        ::munmap(old, oldCapacity);
    }

private:
    FileBuffer() = default;

    void allocate(std::size_t capacity) {
        // A small buffer is faulted in by the kernel in one go; a large one gets huge pages
        // (which MAP_POPULATE would pre-empt with small ones).
        constexpr std::size_t kLarge = std::size_t(4) << 20;
        int flags = MAP_PRIVATE | MAP_ANONYMOUS | (capacity < kLarge ? MAP_POPULATE : 0);
        void* p = ::mmap(nullptr, capacity, PROT_READ | PROT_WRITE, flags, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        detail::adviseHugePages(p, capacity);
        data_ = static_cast<char*>(p);
        capacity_ = capacity;
    }
    void release() {
        if (data_ != nullptr) ::munmap(data_, capacity_);
    }

    char* data_ = nullptr;
    std::size_t capacity_ = 0;
};

// The whole file in memory: every reader then works on one contiguous buffer.
std::unique_ptr<FileBuffer> readFile(const std::string& path, const std::string& extension) {
    FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (file.fd < 0) {
        int error = errno;
        std::string message = std::string("cannot open: ") + std::strerror(error);
        if (error == ENOENT && extension.empty() && path.find('/') == std::string::npos) {
            message += " (and not a primitive: sphere, cube, plane or torus)";
        }
        fail(path, message);
    }
    struct stat info {};
    if (::fstat(file.fd, &info) != 0) {
        fail(path, std::string("cannot open: ") + std::strerror(errno));
    }
    if (S_ISDIR(info.st_mode)) fail(path, std::string("cannot open: ") + std::strerror(EISDIR));

    // Checked before reading, so that a wrong file costs nothing however large it is.
    if (extension != ".obj" && extension != ".ply" && extension != ".stl" && extension != ".off") {
        fail(path, "unknown mesh format '" + extension + "' (expected .obj, .ply, .stl or .off)");
    }
    const bool regular = S_ISREG(info.st_mode);
    if (regular && static_cast<std::uint64_t>(info.st_size) > kMaxMeshFileBytes) {
        fail(path, "file larger than any mesh within the limits");
    }
    // A regular file of size 0 may still have contents (procfs, sysfs): those are read.
    if (regular && info.st_size > 0) {
        if (auto mapped = FileBuffer::map(file.fd, static_cast<std::size_t>(info.st_size))) {
            return mapped;
        }
    }

    // One byte more than the file's size, so that the end shows without growing the buffer; a
    // pipe or device starts small and doubles.
    auto buffer = std::make_unique<FileBuffer>(regular ? static_cast<std::size_t>(info.st_size) + 1
                                                       : std::size_t(1) << 16);
    FileBuffer& bytes = *buffer;
    for (;;) {
        if (bytes.size == bytes.capacity()) {
            if (bytes.size > kMaxMeshFileBytes) {
                fail(path, "file larger than any mesh within the limits");
            }
            bytes.grow(2 * bytes.capacity());
        }
        ssize_t got = ::read(file.fd, bytes.data() + bytes.size, bytes.capacity() - bytes.size);
        if (got < 0) {
            if (errno == EINTR) continue;
            fail(path, std::string("cannot read: ") + std::strerror(errno));
        }
        if (got == 0) break;
        bytes.size += static_cast<std::size_t>(got);
    }
    return buffer;
}

}  // namespace

// The readers check their own input as they go, with line numbers; this is the contract the
// rest of the renderer relies on, checked once more for every source of meshes.
void validateMesh(const TriangleMesh& mesh, const std::string& path) {
    if (mesh.triangles.empty()) fail(path, "no triangles");
    if (mesh.positions.size() > kMaxMeshVertices) {
        fail(path, std::to_string(mesh.positions.size()) + " vertices (the limit is " +
                       std::to_string(kMaxMeshVertices) + ")");
    }
    if (mesh.triangles.size() > kMaxMeshTriangles) {
        fail(path, std::to_string(mesh.triangles.size()) + " triangles (the limit is " +
                       std::to_string(kMaxMeshTriangles) + ")");
    }
    const std::size_t positionCount = mesh.positions.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (std::uint32_t index : mesh.triangles[t]) {
            if (index >= positionCount) {
                fail(path, "triangle " + std::to_string(t) + " references vertex " +
                               std::to_string(index) + " of " + std::to_string(positionCount));
            }
        }
    }
    if (mesh.normalTriangles.empty()) return;
    if (mesh.normalTriangles.size() != mesh.triangles.size()) {
        fail(path, "file normals do not cover every triangle");
    }
    const std::size_t normalCount = mesh.normals.size();
    for (std::size_t t = 0; t < mesh.normalTriangles.size(); ++t) {
        for (std::uint32_t index : mesh.normalTriangles[t]) {
            if (index >= normalCount) {
                fail(path, "triangle " + std::to_string(t) + " references normal " +
                               std::to_string(index) + " of " + std::to_string(normalCount));
            }
        }
    }
}

bool isPrimitiveSpec(const std::string& name) { return namesPrimitive(name); }

TriangleMesh loadMesh(const std::string& pathOrPrimitive) {
    const std::string& path = pathOrPrimitive;
    TriangleMesh mesh;
    if (isPrimitiveSpec(path)) {
        mesh = makePrimitive(path);
        validateMesh(mesh, path);
        return mesh;
    }
    try {
        std::string extension = extensionOf(path);
        std::unique_ptr<FileBuffer> buffer = readFile(path, extension);
        std::string_view bytes(buffer->data(), buffer->size);
        if (bytes.empty()) fail(path, "empty file");
        if (extension == ".obj") {
            mesh = readObj(bytes, path);
        } else if (extension == ".ply") {
            mesh = readPly(bytes, path);
        } else if (extension == ".stl") {
            mesh = readStl(bytes, path);
        } else {
            mesh = readOff(bytes, path);
        }
    } catch (const std::bad_alloc&) {
        // The readers bound every allocation by the file's size and the mesh limits, so this
        // means a large but valid file on a machine without the memory for it.
        fail(path, "not enough memory to load the mesh");
    }
    validateMesh(mesh, path);
    return mesh;
}

}  // namespace shadelab
