// The triangle store's memory (see triangle_store.h).
#include "shadelab/render/tiled/triangle_store.h"

#include <utility>

#include "shadelab/core/huge_page_allocator.h"

namespace shadelab::detail {

TriangleStore& TriangleStore::operator=(TriangleStore&& other) noexcept {
    if (this != &other) {
        release();
        data_ = std::exchange(other.data_, nullptr);
        capacityBlocks_ = std::exchange(other.capacityBlocks_, 0);
    }
    return *this;
}

void TriangleStore::reset(std::size_t triangleCount, std::size_t rangeCount) {
    std::size_t blocks = (triangleCount + kBlockTriangles - 1) / kBlockTriangles + rangeCount;
    if (blocks > capacityBlocks_) {
        release();
        data_ = HugePageAllocator<TileTriangle>().allocate(blocks * kBlockTriangles);
        capacityBlocks_ = blocks;
    }
    nextBlock_.store(0, std::memory_order_relaxed);
}

void TriangleStore::release() {
    if (data_) HugePageAllocator<TileTriangle>().deallocate(data_, 0);
    data_ = nullptr;
    capacityBlocks_ = 0;
}

}  // namespace shadelab::detail
