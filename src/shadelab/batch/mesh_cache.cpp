// The batch's shared mesh cache (mesh_cache.h).
#include "shadelab/batch/mesh_cache.h"

namespace shadelab {

std::size_t meshBytes(const TriangleMesh& mesh) {
    std::size_t bytes =
        mesh.positions.size() * sizeof(Vec3) + mesh.triangles.size() * sizeof(Triangle) +
        mesh.normals.size() * sizeof(Vec3) + mesh.normalTriangles.size() * sizeof(Triangle) +
        mesh.colors.size() * sizeof(Vec3) + mesh.colorTriangles.size() * sizeof(Triangle) +
        mesh.materialIds.size() * sizeof(std::uint32_t) +
        mesh.materials.size() * sizeof(MeshMaterial);
    return bytes;
}

std::shared_ptr<const CachedMesh> MeshCache::get(const std::string& key,
                                                 const std::function<TriangleMesh()>& load,
                                                 bool& loaded) {
    loaded = false;
    bool waits = false;
    std::promise<std::shared_ptr<const CachedMesh>> promise;
    Future future;
    {
        std::lock_guard lock(mutex_);
        auto found = entries_.find(key);
        if (found != entries_.end()) {
            recent_.splice(recent_.begin(), recent_, found->second.recent);
            future = found->second.future;
            waits = !found->second.ready;
            waiting_ += waits;
        } else {
            recent_.push_front(key);
            Entry entry;
            entry.future = promise.get_future().share();
            entry.recent = recent_.begin();
            future = entry.future;
            entries_.emplace(key, std::move(entry));
            loaded = true;
        }
    }
    if (!loaded) {
        // Waits for the caller that loads it; rethrows its error.
        struct Done {
            MeshCache& cache;
            bool counted;
            ~Done() {
                if (!counted) return;
                std::lock_guard lock(cache.mutex_);
                --cache.waiting_;
            }
        } done{*this, waits};
        return future.get();
    }
    try {
        auto mesh = std::make_shared<CachedMesh>();
        mesh->meshes.push_back(load());
        mesh->bytes = meshBytes(mesh->meshes.front());
        promise.set_value(mesh);
        std::lock_guard lock(mutex_);
        ++loads_;
        Entry& entry = entries_.at(key);
        entry.ready = true;
        entry.bytes = mesh->bytes;
        bytes_ += mesh->bytes;
        evictLocked();
        return mesh;
    } catch (...) {
        promise.set_exception(std::current_exception());
        std::lock_guard lock(mutex_);
        auto found = entries_.find(key);
        recent_.erase(found->second.recent);
        entries_.erase(found);
        throw;
    }
}

void MeshCache::evictLocked() {
    // From the least recently used; a mesh still loading is not counted yet and stays. The
    // caller's own mesh may go too (one over the bound): it holds it for as long as it needs.
    auto it = recent_.end();
    while (bytes_ > bound_ && it != recent_.begin()) {
        --it;
        auto found = entries_.find(*it);
        if (!found->second.ready) continue;
        found->second.future.get()->kept = false;
        bytes_ -= found->second.bytes;
        entries_.erase(found);
        it = recent_.erase(it);
    }
}

std::size_t MeshCache::bytesKept() const {
    std::lock_guard lock(mutex_);
    return bytes_;
}

std::size_t MeshCache::meshesKept() const {
    std::lock_guard lock(mutex_);
    std::size_t count = 0;
    for (const auto& [key, entry] : entries_) count += entry.ready;
    return count;
}

std::size_t MeshCache::waiting() const {
    std::lock_guard lock(mutex_);
    return waiting_;
}

std::size_t MeshCache::loads() const {
    std::lock_guard lock(mutex_);
    return loads_;
}

}  // namespace shadelab
