// The triangle store: the set-up triangles (records) of one object, shared by its ranges.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "shadelab/render/tiled/record.h"

namespace shadelab::detail {

// Each range fills blocks of kBlockTriangles records that it takes in turn from a shared
// counter. Storage is reserved for the worst case (every triangle survives) but only the blocks
// in use are ever touched, so a frame that culls three quarters of a mesh touches a quarter of
// the memory (a vector per range reserved for all of its triangles would touch a whole huge page
// per range).
class TriangleStore {
public:
    static constexpr std::uint32_t kBlockTriangles = 1024;

    TriangleStore() = default;
    TriangleStore(TriangleStore&& other) noexcept { *this = std::move(other); }
    TriangleStore& operator=(TriangleStore&& other) noexcept;
    ~TriangleStore() { release(); }

    // Makes room for triangleCount triangles set up by rangeCount ranges, and empties the store.
    void reset(std::size_t triangleCount, std::size_t rangeCount);
    // The first index of a fresh block (thread-safe).
    std::uint32_t takeBlock() {
        return nextBlock_.fetch_add(1, std::memory_order_relaxed) * kBlockTriangles;
    }
    TileTriangle& operator[](std::uint32_t i) { return data_[i]; }
    const TileTriangle& operator[](std::uint32_t i) const { return data_[i]; }

private:
    void release();
    TileTriangle* data_ = nullptr;
    std::size_t capacityBlocks_ = 0;
    std::atomic<std::uint32_t> nextBlock_{0};
};

}  // namespace shadelab::detail
