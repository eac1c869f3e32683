// The meshes a batch shares between its jobs and workers: loaded once, kept in least recently
// used order within a bound of bytes. A mesh over the bound on its own is loaded, used by the
// jobs waiting for it, and not kept.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// One loaded mesh, as the Renderer takes it (a list of one), so that a job of one object renders
// the cached mesh itself.
struct CachedMesh {
    std::vector<TriangleMesh> meshes;
    std::size_t bytes = 0;
    // Whether the cache still keeps it: false once evicted, or for a mesh it never kept.
    mutable std::atomic<bool> kept{true};
};

// The bytes a mesh's arrays hold, which the cache's bound counts.
std::size_t meshBytes(const TriangleMesh& mesh);

class MeshCache {
public:
    explicit MeshCache(std::size_t boundBytes) : bound_(boundBytes) {}

    // The mesh of key (a file's path, size and time, or a primitive's spec), loading it with load
    // when it is not kept. Two callers asking for one key while it loads share the one load (the
    // second waits); a load that throws is not kept, and each waiting caller gets its exception.
    // loaded says whether this call did the loading.
    std::shared_ptr<const CachedMesh> get(const std::string& key,
                                          const std::function<TriangleMesh()>& load, bool& loaded);

    std::size_t bytesKept() const;
    std::size_t meshesKept() const;
    std::size_t loads() const;    // meshes loaded (successfully) since the cache was made
    std::size_t waiting() const;  // callers waiting now for another caller's load

private:
    using Future = std::shared_future<std::shared_ptr<const CachedMesh>>;
    struct Entry {
        Future future;
        bool ready = false;
        std::size_t bytes = 0;
        std::list<std::string>::iterator recent;  // its place in recent_
    };
    void evictLocked();

    mutable std::mutex mutex_;
    std::size_t bound_;
    std::size_t bytes_ = 0, loads_ = 0, waiting_ = 0;
    std::unordered_map<std::string, Entry> entries_;
    std::list<std::string> recent_;  // most recently used first
};

}  // namespace shadelab
