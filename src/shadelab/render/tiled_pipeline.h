// The tiled pipeline: the fast path, pixel for pixel equal to the reference pipeline.
//
//   front end  per object: the vertex stage, then triangle ranges set up in parallel
//              (geometry_stage.h), each range binning its triangles into 128x128 tiles with
//              compact per-tile index lists;
//   back end   once for the whole frame, tiles in parallel, each owned by one thread: every
//              triangle of the tile in submission order (object by object, range by range) goes
//              through coverage and the depth test against the tile's own depth buffer, and
//              each pixel that passes is shaded then, as in the reference rasterizer (flat and
//              Gouraud colours at once, Phong pixels through a stream lit in passes of up to 64);
//              the finished tile is written out (as 8-bit pixels when there is no
//              supersampling).
//
// The frame's depth and colour therefore live only in per-thread tile buffers that stay in
// cache: no frame-sized buffer is cleared, and no separate resolve pass reads one back.
// The output equals the reference's because each pixel sees the same triangles in the same
// order with the same depth arithmetic, and ends with the colour of the same last depth-passing
// triangle, computed with the same weights; it cannot depend on the thread count because a tile is
// one task.
#pragma once

#include <emmintrin.h>

#include <array>
#include <atomic>
#include <cstring>
#include <memory>
#include <utility>

#include "shadelab/core/colour.h"
#include "shadelab/image/image.h"
#include "shadelab/raster/tile_coverage.h"
#include "shadelab/raster/tile_encode.h"
#include "shadelab/render/frame_target.h"
#include "shadelab/shading/illumination_batch.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

// 128 pixels a side: a thread's depth, colour and stream buffers (about 800 KB) stay in its L2
// cache, and against 64 there are a quarter as many tiles to set up and write out and fewer
// triangles that straddle two (frames 1-4% faster, the bunny's the most; 256 was 12% slower).
constexpr int kTileSize = 128;
constexpr unsigned kTileShift = 7;
static_assert(kTileSize == 1 << kTileShift);

// Copies n bytes (a multiple of 16) to dst (16-byte aligned) with streaming stores, which skip
// reading each destination cache line first: for what the renderer writes once and does not read
// back soon (the image's rows, the triangle records, which only the back end reads). The caller
// fences (_mm_sfence) before another thread may read dst.
__attribute__((always_inline)) inline void streamAligned(void* dst, const void* src,
                                                         std::size_t n) {
    auto* out = static_cast<char*>(dst);
    const auto* in = static_cast<const char*>(src);
    for (std::size_t i = 0; i < n; i += 16)
        _mm_stream_si128(reinterpret_cast<__m128i*>(out + i),
                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i)));
}

// The same where dst or n may not be a multiple of 16 (then an ordinary copy).
inline void streamCopy(void* dst, const void* src, std::size_t n) {
    if (reinterpret_cast<std::uintptr_t>(dst) % 16 != 0 || n % 16 != 0)
        std::memcpy(dst, src, n);
    else
        streamAligned(dst, src, n);
}

// A set-up triangle as the back end needs it. Varyings stay where they are: in the vertex stage
// output for whole triangles, or in the range's own store for pieces of clipped ones. Aligned to
// a cache line, the 106 bytes take exactly two, the two the back end prefetches (unaligned, a
// record spanned three lines in two cases of three).
struct alignas(64) TileTriangle {
    TriangleSetup setup;
    std::uint32_t varyingOffset[3];  // in floats, per input vertex (source order)
    bool clippedVaryings;            // varyings in the range's store, not the vertex stage's
    bool backFace;
    Vec3 faceColour;
};

// Writes the record of a triangle wholly inside (InsideTriangle) into slot, as
// setupTriangleWithArea and the emitters of prepareMeshTiled would fill it field by field: its
// eight 16-byte pieces built in registers from the three vertices (each a FixedVertex of x, y,
// z, invW, so the set-up is mostly their transpose), and streamed out whole. Filled field by
// field on the stack, then copied, the record was read back in pieces its narrower stores could
// not forward to: a stall for every triangle (sphere frames were 2-3% slower).
template <int K>
__attribute__((always_inline)) inline void writeInsideRecord(TileTriangle& slot,
                                                             const InsideTriangle& t,
                                                             __m128 faceColour = _mm_setzero_ps()) {
    static_assert(sizeof(FixedVertex) == 16 && offsetof(FixedVertex, y) == 4 &&
                  offsetof(FixedVertex, z) == 8 && offsetof(FixedVertex, invW) == 12);
    static_assert(offsetof(TriangleSetup, y) == 12 && offsetof(TriangleSetup, doubleArea) == 24 &&
                  offsetof(TriangleSetup, invDoubleArea) == 32 &&
                  offsetof(TriangleSetup, z) == 36 && offsetof(TriangleSetup, invW) == 48 &&
                  offsetof(TriangleSetup, source) == 60 &&
                  offsetof(TriangleSetup, frontFacing) == 63 &&
                  offsetof(TriangleSetup, bounds) == 64 && sizeof(TriangleSetup) == 80);
    static_assert(offsetof(TileTriangle, varyingOffset) == 80 &&
                  offsetof(TileTriangle, clippedVaryings) == 92 &&
                  offsetof(TileTriangle, backFace) == 93 &&
                  offsetof(TileTriangle, faceColour) == 96 && sizeof(TileTriangle) == 128);
    auto load = [](const FixedVertex* v) {
        return _mm_loadu_si128(reinterpret_cast<const __m128i*>(v));
    };
    const __m128i a = load(t.a), b = load(t.b), c = load(t.c);
    // A front face (negative area) swaps its second and third vertices, as the set-up does.
    const bool front = t.area < 0;
    const __m128i swap = _mm_set1_epi32(-static_cast<int>(front));
    const __m128i second = _mm_or_si128(_mm_and_si128(swap, c), _mm_andnot_si128(swap, b));
    const __m128i third = _mm_or_si128(_mm_and_si128(swap, b), _mm_andnot_si128(swap, c));
    const std::int64_t doubleArea = front ? -t.area : t.area;
    const float invDoubleArea = 1.0f / static_cast<float>(doubleArea);
    // source {0, 1, 2} or {0, 2, 1}, then frontFacing: the bytes 60-63, little-endian.
    const std::int32_t sourceAndFacing = front ? 0x01010200 : 0x00020100;

    const __m128i xyAS = _mm_unpacklo_epi32(a, second);  // a.x s.x a.y s.y
    const __m128i zwAS = _mm_unpackhi_epi32(a, second);  // a.z s.z a.w s.w
    __m128i piece[8];
    // x0 x1 x2 y0
    piece[0] = _mm_unpacklo_epi64(xyAS, _mm_unpacklo_epi32(third, _mm_shuffle_epi32(a, 0x55)));
    // y1 y2, doubleArea
    piece[1] = _mm_unpackhi_epi64(_mm_unpacklo_epi32(second, third),
                                  _mm_slli_si128(_mm_cvtsi64_si128(doubleArea), 8));
    // invDoubleArea z0 z1 z2
    const __m128i zAST = _mm_unpacklo_epi64(zwAS, _mm_unpackhi_epi32(third, _mm_setzero_si128()));
    piece[2] = _mm_or_si128(_mm_slli_si128(zAST, 4), _mm_castps_si128(_mm_set_ss(invDoubleArea)));
    // invW0 invW1 invW2, source and frontFacing
    piece[3] = _mm_unpackhi_epi64(
        zwAS, _mm_unpackhi_epi32(third, _mm_set_epi32(sourceAndFacing, 0, 0, 0)));
    piece[4] = _mm_set_epi32(t.bounds.y1, t.bounds.x1, t.bounds.y0, t.bounds.x0);
    // varyingOffset, clippedVaryings false, backFace (byte 93)
    piece[5] = _mm_set_epi32(front ? 0 : 0x100, static_cast<std::int32_t>(t.vertexIds[2] * K),
                             static_cast<std::int32_t>(t.vertexIds[1] * K),
                             static_cast<std::int32_t>(t.vertexIds[0] * K));
    piece[6] = _mm_castps_si128(faceColour);  // faceColour, then 4 bytes of padding
    piece[7] = _mm_setzero_si128();           // the padding
    auto* out = reinterpret_cast<__m128i*>(&slot);
    for (int i = 0; i < 8; ++i) _mm_stream_si128(out + i, piece[i]);
}

// The set-up triangles of one object, shared by its ranges: each range fills blocks of
// kBlockTriangles that it takes in turn from a shared counter. Storage is reserved for the worst
// case (every triangle survives) but only the blocks in use are ever touched, so a frame that
// culls three quarters of a mesh touches a quarter of the memory. (A vector per range reserved
// for all of its triangles made every range touch a whole huge page: 244 MB zeroed for the 1M
// sphere's first frame instead of ~30.)
class TriangleStore {
public:
    static constexpr std::uint32_t kBlockTriangles = 1024;

    TriangleStore() = default;
    TriangleStore(TriangleStore&& other) noexcept { *this = std::move(other); }
    TriangleStore& operator=(TriangleStore&& other) noexcept {
        if (this != &other) {
            release();
            data_ = std::exchange(other.data_, nullptr);
            capacityBlocks_ = std::exchange(other.capacityBlocks_, 0);
        }
        return *this;
    }
    ~TriangleStore() { release(); }

    // Makes room for triangleCount triangles set up by rangeCount ranges, and empties the store.
    void reset(std::size_t triangleCount, std::size_t rangeCount) {
        std::size_t blocks = (triangleCount + kBlockTriangles - 1) / kBlockTriangles + rangeCount;
        if (blocks > capacityBlocks_) {
            release();
            data_ = HugePageAllocator<TileTriangle>().allocate(blocks * kBlockTriangles);
            capacityBlocks_ = blocks;
        }
        nextBlock_.store(0, std::memory_order_relaxed);
    }
    // The first index of a fresh block (thread-safe).
    std::uint32_t takeBlock() {
        return nextBlock_.fetch_add(1, std::memory_order_relaxed) * kBlockTriangles;
    }
    TileTriangle& operator[](std::uint32_t i) { return data_[i]; }
    const TileTriangle& operator[](std::uint32_t i) const { return data_[i]; }

private:
    void release() {
        if (data_) HugePageAllocator<TileTriangle>().deallocate(data_, 0);
        data_ = nullptr;
        capacityBlocks_ = 0;
    }
    TileTriangle* data_ = nullptr;
    std::size_t capacityBlocks_ = 0;
    std::atomic<std::uint32_t> nextBlock_{0};
};

struct TileGrid {
    int columns, rows;
    TileGrid(int width, int height)
        : columns((width + kTileSize - 1) / kTileSize),
          rows((height + kTileSize - 1) / kTileSize) {}
    int count() const { return columns * rows; }
};

// One range of triangles after the front end: the store indices of its triangles in submission
// order, and its tile bins in compressed rows: the triangles of tile t are
// store[order[binStart[t] .. binStart[t + 1])].
struct BinnedRange {
    static constexpr std::uint32_t kSeveralTiles = ~std::uint32_t{0};

    // A triangle of the range: its store index, and its one tile or kSeveralTiles. Most
    // triangles of a dense mesh lie in one tile, and binRange then reads these eight bytes for
    // it instead of its record again.
    struct Entry {
        std::uint32_t index, tile;
    };
    // The tiles of a triangle in several, first to last column and row, one for each entry of
    // kSeveralTiles in order: binRange reading them from the triangles' records instead, which
    // the set-up has just streamed out to memory, missed the cache for every one (several
    // thousand of the bunny's 31,000 drawn triangles).
    struct TileSpan {
        std::uint16_t column0, row0, column1, row1;
    };
    std::vector<Entry> triangles;
    std::vector<TileSpan> spans;
    std::vector<float> clippedVaryings;
    // Counted as the triangles are appended (countTiles), then prefix sums (binRange).
    std::vector<std::uint32_t> binStart;
    HugeVector<std::uint32_t> order;
    SetupCounters counters;

    // Empties the range for a new frame.
    void clear(const TileGrid& grid) {
        triangles.clear();
        spans.clear();
        clippedVaryings.clear();
        binStart.assign(grid.count() + 1, 0);
        counters = {};
    }
    // Counts the tiles that bounds (within the viewport, so non-negative: the divisions are
    // shifts) touch, and returns the one tile or kSeveralTiles. Inlined into the set-up loop.
    __attribute__((always_inline)) std::uint32_t countTiles(const PixelRect& bounds,
                                                            const TileGrid& grid) {
        const unsigned tx0 = static_cast<unsigned>(bounds.x0) >> kTileShift;
        const unsigned tx1 = static_cast<unsigned>(bounds.x1 - 1) >> kTileShift;
        const unsigned ty0 = static_cast<unsigned>(bounds.y0) >> kTileShift;
        const unsigned ty1 = static_cast<unsigned>(bounds.y1 - 1) >> kTileShift;
        const auto columns = static_cast<unsigned>(grid.columns);
        if (tx0 == tx1 && ty0 == ty1) {
            const std::uint32_t tile = ty0 * columns + tx0;
            ++binStart[tile + 1];
            return tile;
        }
        for (unsigned ty = ty0; ty <= ty1; ++ty)
            for (unsigned tx = tx0; tx <= tx1; ++tx) ++binStart[ty * columns + tx + 1];
        // Under 2^16: kMaxImageSide samples times SSAA 16 at most is 2048 tiles a side.
        static_assert(kMaxImageSide * 16 / kTileSize < 0x10000);
        spans.push_back({static_cast<std::uint16_t>(tx0), static_cast<std::uint16_t>(ty0),
                         static_cast<std::uint16_t>(tx1), static_cast<std::uint16_t>(ty1)});
        return kSeveralTiles;
    }
    // Appends a triangle in tile (countTiles') to the range, taking a new block of the store
    // when the last is full.
    TileTriangle& append(TriangleStore& store, std::uint32_t tile) {
        std::uint32_t index =
            triangles.empty() || (triangles.back().index + 1) % TriangleStore::kBlockTriangles == 0
                ? store.takeBlock()
                : triangles.back().index + 1;
        triangles.push_back({index, tile});
        return store[index];
    }
};

// Where a record's vertices' varyings lie (at varyingOffset from there): in the range's own store
// for the pieces of a clipped triangle, else in the vertex stage's output.
inline const float* varyingsOf(const TileTriangle& t, const BinnedRange& range,
                               const VertexStageOutput& vertices) {
    return t.clippedVaryings ? range.clippedVaryings.data() : vertices.varyings.data();
}

// A counting sort by tile, which keeps each tile's triangles in submission order: the counts
// made as the triangles were appended (countTiles) to bin starts, then the store indices into
// their bins.
inline void binRange(BinnedRange& range, const TileGrid& grid) {
    std::vector<std::uint32_t>& start = range.binStart;
    for (int i = 0; i < grid.count(); ++i) start[i + 1] += start[i];
    range.order.resize(start[grid.count()]);
    thread_local std::vector<std::uint32_t> fill;
    fill.assign(start.begin(), start.end() - 1);
    std::uint32_t* const order = range.order.data();
    const BinnedRange::TileSpan* span = range.spans.data();
    for (const BinnedRange::Entry& entry : range.triangles) {
        const std::uint32_t i = entry.index;
        if (entry.tile != BinnedRange::kSeveralTiles) {
            order[fill[entry.tile]++] = i;
            continue;
        }
        const BinnedRange::TileSpan& tiles = *span++;
        for (int ty = tiles.row0; ty <= tiles.row1; ++ty)
            for (int tx = tiles.column0; tx <= tiles.column1; ++tx)
                order[fill[ty * grid.columns + tx]++] = i;
    }
}

// The call operators of several lambdas in one object (the set-up's two kinds of triangle).
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};

// Per-object memory the tiled pipeline keeps from frame to frame, so that a second frame of the
// same scene touches no new pages.
struct TiledWorkspace {
    VertexStageOutput vertices;
    // Gouraud: blocks of kGouraudBlock vertices of which a triangle that survived set-up uses one
    HugeVector<std::uint8_t> usedBlocks;
    TriangleStore triangles;
    std::vector<BinnedRange> ranges;
};

// Flat shading's face colours, kBatchLanes faces at a time through the SIMD kernel, as the
// set-up appends them: the same bits as FlatShader::face in setUpTriangles (faceLightingInput,
// normalised in the kernel as normalizeForShading does; negating before normalising gives the
// negated unit normal). A triangle wholly inside waits here for its colour and then has its
// record streamed out whole, like the other shaders'. (Lit after the set-up of its range instead,
// each colour stored into a record written a megabyte earlier, flat frames of the bunny and the
// sphere were 7% slower on 2 threads, 3% faster on 1.) A piece of a clipped triangle has its
// record written at once and takes its colour into it.
class FaceBatch {
public:
    FaceBatch(const ShadingMesh& mesh, const VertexStageOutput& vs, const FlatShader& shader,
              const Mat4& normalFromObject)
        : mesh_(mesh), vs_(vs), shader_(shader), normalFromObject_(normalFromObject) {}

    void addInside(TileTriangle& slot, const InsideTriangle& t) {
        waiting_[count_] = {&slot, t, true};
        if (++count_ == kBatchLanes) flush();
    }
    void addClipped(TileTriangle& slot, std::uint32_t face) {
        waiting_[count_] = {&slot, InsideTriangle{}, false};
        waiting_[count_].triangle.face = face;
        if (++count_ == kBatchLanes) flush();
    }
    // Lights the faces waiting and writes their records.
    void flush() {
        if (count_ == 0) return;
        for (int l = 0; l < kBatchLanes; ++l) {
            const Waiting& w = waiting_[std::min(l, count_ - 1)];
            const bool backFace = w.inside ? w.triangle.area > 0 : w.slot->backFace;
            const FaceLightingInput in = faceLightingInput(
                mesh_, vs_, normalFromObject_, w.triangle.face, backFace && shader_.twoSided);
            for (int c = 0; c < 3; ++c) {
                batch_.positionView[c][l] = in.centroidView[c];
                batch_.normalView[c][l] = in.normalView[c];
            }
        }
        illuminate_(*shader_.lighting, batch_);
        for (int l = 0; l < count_; ++l) {
            const Waiting& w = waiting_[l];
            const Vec3 colour{batch_.colour[0][l], batch_.colour[1][l], batch_.colour[2][l]};
            if (w.inside)
                writeInsideRecord<FlatShader::kVaryingCount>(
                    *w.slot, w.triangle, _mm_setr_ps(colour.x, colour.y, colour.z, 0.0f));
            else
                w.slot->faceColour = colour;
        }
        count_ = 0;
    }

private:
    struct Waiting {
        TileTriangle* slot;
        InsideTriangle triangle;  // only its face, for a clipped piece
        bool inside;
    };
    const ShadingMesh& mesh_;
    const VertexStageOutput& vs_;
    const FlatShader& shader_;
    const Mat4& normalFromObject_;
    const IlluminateBatchFn illuminate_ = illuminateBatchForThisCpu();
    IlluminationBatch batch_;
    Waiting waiting_[kBatchLanes];
    int count_ = 0;
};

inline int roundUpToMultiple(int n, int m) { return (n + m - 1) / m * m; }

// The front end of one object: its vertex stage, set-up and bins, into workspace.
template <class Shader>
void prepareMeshTiled(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
                      FrameTarget& target, TiledWorkspace& workspace) {
    constexpr int K = Shader::kVaryingCount;
    constexpr std::size_t kRangeTriangles = 1 << 13;  // at most, in a range of the set-up

    const FrontEndParams params{
        draw.clipFromView, draw.cull,     draw.screenSpaceVaryings,
        target.width,      target.height, guardBandPlanes(target.width, target.height)};
    VertexStageOutput& vs = workspace.vertices;
    {
        StageTimer timer(target.stats.vertexMs);
        runVertexStage<true>(mesh, draw.viewFromObject, draw.clipFromView, shader, params.planes,
                             target.width, target.height, target.threads, vs);
    }
    // Gouraud: which vertices the triangles that survive set-up use, lit afterwards.
    constexpr bool kLightsUsedVertices = std::is_same_v<Shader, GouraudShader>;
    if constexpr (kLightsUsedVertices)
        workspace.usedBlocks.assign((mesh.positions.size() + kGouraudBlock - 1) / kGouraudBlock, 0);
    const Mat4 normalFromObject = normalMatrix(draw.viewFromObject);
    const TileGrid grid(target.width, target.height);

    StageTimer setUpTimer(target.stats.setupMs);
    const std::size_t triangleCount = mesh.triangles.size();
    const int workers = target.threads > 0 ? target.threads : hardwareThreads();
    auto rangesOf = [&](std::size_t size) {
        return static_cast<int>((triangleCount + size - 1) / size);
    };
    // Ranges of at most kRangeTriangles, as many for each worker and at least two, in equal
    // parts: the bunny's 69,666 triangles made 8 ranges of 8192 and a half one, and one worker
    // waited for the other's last (Phong frames of the bunny were 2-2.5% slower, flat 1-2.5%;
    // Gouraud's are within 1.5%, and the sphere's 122 ranges unchanged). Not below a thousand
    // triangles a range, where a range costs more than it shares. Each tile still takes its
    // triangles in submission order, so the image does not depend on the split.
    const int rangeCount = std::max(
        1, std::min(roundUpToMultiple(rangesOf(kRangeTriangles), 2 * workers), rangesOf(1024)));
    const std::size_t rangeTriangles = (triangleCount + rangeCount - 1) / rangeCount;
    std::vector<BinnedRange>& ranges = workspace.ranges;
    ranges.resize(rangeCount);
    TriangleStore& store = workspace.triangles;
    store.reset(triangleCount, static_cast<std::size_t>(rangeCount));
    parallelFor(rangeCount, target.threads, [&](int r) {
        BinnedRange& range = ranges[r];
        range.clear(grid);
        const std::size_t begin = std::min(triangleCount, r * rangeTriangles);
        const std::size_t end = std::min(triangleCount, begin + rangeTriangles);
        // Room for every triangle of the range at once: grown by doubling, a first frame's
        // vectors were copied into fresh memory again and again (about 50 of the 920 page
        // faults of a whole `shadelab render` of the bunny).
        range.triangles.reserve(end - begin);
        constexpr bool kBatchedFaces = std::is_same_v<Shader, FlatShader>;
        struct NoFaceBatch {};
        auto faceBatch = [&] {
            if constexpr (kBatchedFaces)
                return FaceBatch(mesh, vs, shader, normalFromObject);
            else
                return NoFaceBatch{};
        }();
        // A piece of a clipped triangle (setUpTriangles gives every triangle wholly inside to
        // emitInside): its varyings go to the range's own store.
        auto emitClipped = [&](const SetTriangle& s) {
            TileTriangle& slot = range.append(store, range.countTiles(s.setup->bounds, grid));
            TileTriangle local{};  // whole lines are streamed: the padding too
            TileTriangle& t = kBatchedFaces ? slot : local;
            t.setup = *s.setup;
            t.backFace = s.backFace;
            t.faceColour = s.faceColour;
            t.clippedVaryings = true;
            for (int k = 0; k < 3; ++k) {
                t.varyingOffset[k] = static_cast<std::uint32_t>(range.clippedVaryings.size());
                range.clippedVaryings.insert(range.clippedVaryings.end(), s.fan[k]->varyings,
                                             s.fan[k]->varyings + K);
            }
            if constexpr (kBatchedFaces) {
                faceBatch.addClipped(slot, s.face);
            } else {
                // Streamed to the store, so that the set-up does not wait for each line to be
                // read in first.
                static_assert(sizeof(TileTriangle) % 16 == 0 && alignof(TileTriangle) >= 16);
                streamAligned(&slot, &local, sizeof local);
            }
        };
        // Inlined into the set-up loop: called out of line, its register saves and restores
        // were a fifth of its instructions.
        auto emitInside = [&](const InsideTriangle& s) __attribute__((always_inline)) {
            TileTriangle& slot = range.append(store, range.countTiles(s.bounds, grid));
            if constexpr (kLightsUsedVertices)
                for (int k = 0; k < 3; ++k) {
                    // Ranges share vertices. Read first, so that a block's flag is written once:
                    // a store for each vertex of each triangle, to flags a vertex each, had the
                    // two cores take the same cache lines from each other all through the
                    // bunny's set-up (lighting every vertex made its frames 5.6% faster, and the
                    // sphere's, a third of whose vertices are used, 13% slower).
                    std::atomic_ref<std::uint8_t> block(
                        workspace.usedBlocks[s.vertexIds[k] / kGouraudBlock]);
                    if (!block.load(std::memory_order_relaxed))
                        block.store(1, std::memory_order_relaxed);
                }
            if constexpr (kBatchedFaces)
                faceBatch.addInside(slot, s);
            else
                writeInsideRecord<K>(slot, s);
        };
        setUpTriangles<!kBatchedFaces>(mesh, vs, shader, normalFromObject, params, begin, end,
                                       range.counters, Overloaded{emitClipped, emitInside});
        if constexpr (kBatchedFaces) faceBatch.flush();
        _mm_sfence();  // the streamed records are ordered before the range's task ends
        binRange(range, grid);
    });
    for (const BinnedRange& range : ranges) {
        target.addCounters(range.counters);
        target.stats.trianglesBinned += range.triangles.size();
        target.stats.binEntries += range.order.size();
    }
    setUpTimer.stop();
    if constexpr (kLightsUsedVertices) {
        StageTimer timer(target.stats.vertexMs);
        // About a third of a closed mesh's vertices, seen from outside with back faces culled.
        constexpr std::size_t kChunk = 4096;
        const std::size_t n = mesh.positions.size();
        static const GouraudLanesFn lightVertices = gouraudLanesForThisCpu();
        const GouraudLanesJob job{mesh.positions.data(),
                                  mesh.normals.data(),
                                  draw.viewFromObject,
                                  normalFromObject,
                                  shader.lighting,
                                  shader.twoSided && draw.cull != CullMode::Back,
                                  workspace.usedBlocks.data(),
                                  vs.varyings.data()};
        parallelFor(static_cast<int>((n + kChunk - 1) / kChunk), target.threads, [&](int chunk) {
            const std::size_t first = chunk * kChunk;
            lightVertices(job, first, std::min(n, first + kChunk));
        });
    }
}

// What the back end draws of one object: its shader (material) and its front end's output.
template <class Shader>
struct TiledDraw {
    const Shader* shader;
    const TiledWorkspace* workspace;
};

// Where the back end writes finished tiles: encoded straight into image when it is non-null
// (one sample per pixel), else as linear samples into target.colour for the SSAA resolve.
struct TileOutput {
    Image* image = nullptr;
    bool srgb = false;
    Vec3 background;
};

// Shaders whose pixels take their colour as the tile's coverage finds them (TileColourFn): a flat
// or Gouraud colour costs less to compute than to defer. Phong lights each visible pixel once.
template <class Shader>
constexpr bool kShadedWhileCovered =
    std::is_same_v<Shader, FlatShader> || std::is_same_v<Shader, GouraudShader>;

constexpr std::uint32_t kStreamFlush = 1024;
constexpr std::uint32_t kStreamCapacity = kStreamFlush + kTileSize * kTileSize + 16;

// One tile's depth, visibility and colours: per thread, reused for every tile it draws.
struct TileBuffers {
    alignas(64) float depth[kTileSize * kTileSize];
    alignas(64) float colour[3][kTileSize * kTileSize];  // one plane a channel
    // Phong: the pixels that passed and their varyings, lit once more than kStreamFlush wait (a
    // triangle adds at most a tile's pixels, and whole vectors are stored).
    alignas(64) std::uint32_t streamPixel[kStreamCapacity];
    alignas(64) float streamVaryings[PixelStream::kVaryings][kStreamCapacity];
    // Encoded pixels (TileWriter), and the 16 bytes the encoder may store after the last row.
    alignas(64) std::uint8_t bytes[kTileSize * kTileSize * 3 + 16];
};

// Writes a tile's finished colours where TileOutput says: encoded into a tile-sized byte buffer
// that stays in L1 and is copied to the image row by row (byte stores straight into the image
// alias everything, and miss), or as linear samples into target.colour.
struct TileWriter {
    const TileOutput& output;
    FrameTarget& target;
    std::uint8_t backgroundRow[kTileSize * 3];  // a tile's row of encoded background

    TileWriter(const TileOutput& o, FrameTarget& t) : output(o), target(t) {
        for (int x = 0; x < kTileSize; ++x)
            encodePixel(o.background.x, o.background.y, o.background.z, o.srgb,
                        backgroundRow + 3 * x);
    }
    // Whether write() stores quantize() of each channel (8-bit output without the sRGB curve).
    bool encodesLinearBytes() const { return output.image && !output.srgb; }
    // bytes: the tile's kTileSize x kTileSize x 3 buffer; (x, y) in frame coordinates.
    void write(std::uint8_t* bytes, int tx, int ty, int x, int y, float r, float g, float b) const {
        if (output.image)
            encodePixel(r, g, b, output.srgb, bytes + ((y - ty) * kTileSize + (x - tx)) * 3);
        else
            target.colour[static_cast<std::size_t>(y) * target.width + x] = {r, g, b};
    }
    // n pixels of background from (x, y) on.
    void writeBackground(std::uint8_t* bytes, int tx, int ty, int x, int y, int n) const {
        if (output.image) {
            std::uint8_t* out = bytes + ((y - ty) * kTileSize + (x - tx)) * 3;
            std::memcpy(out, backgroundRow, static_cast<std::size_t>(n) * 3);
        } else {
            std::fill_n(target.colour.begin() + static_cast<std::ptrdiff_t>(y) * target.width + x,
                        n, output.background);
        }
    }
    // The tile's pixels from its depth and colour planes (indexed as TileBuffers'): the colour
    // where a triangle was drawn (depth below its cleared 1), else the background.
    void writeColourPlanes(std::uint8_t* bytes, const PixelRect& rect, const float* depth,
                           const float (&colour)[3][kTileSize * kTileSize]) const {
        const int tx = rect.x0, ty = rect.y0;
        if (encodesLinearBytes()) {
            static const TileEncodeFn encode = tileEncodeForThisCpu();
            const std::uint32_t background =
                backgroundRow[0] | (backgroundRow[1] << 8) | (backgroundRow[2] << 16);
            encode(TilePlanes{depth, {colour[0], colour[1], colour[2]}, kTileSize},
                   rect.x1 - rect.x0, rect.y1 - rect.y0, background, bytes, kTileSize * 3);
            return;
        }
        for (int y = rect.y0; y < rect.y1; ++y) {
            const int row = (y - ty) * kTileSize;
            for (int x = 0; x < rect.x1 - rect.x0; ++x) {
                const int i = row + x;
                if (depth[i] < 1.0f)
                    write(bytes, tx, ty, tx + x, y, colour[0][i], colour[1][i], colour[2][i]);
                else
                    writeBackground(bytes, tx, ty, tx + x, y, 1);
            }
        }
    }
    // A tile no triangle touches, written out directly.
    void writeEmptyTile(const PixelRect& rect) const {
        const std::size_t rowBytes = static_cast<std::size_t>(rect.x1 - rect.x0) * 3;
        for (int y = rect.y0; y < rect.y1; ++y) {
            if (output.image)
                streamCopy(output.image->at(rect.x0, y), backgroundRow, rowBytes);
            else
                writeBackground(nullptr, rect.x0, rect.y0, rect.x0, y, rect.x1 - rect.x0);
        }
        if (output.image) _mm_sfence();  // ordered before the tile's task ends
    }
    // The image is written once per frame and not read back by the renderer: its rows go out
    // with streaming stores where they are 16-byte aligned (whole tiles of a width that is a
    // multiple of 16, as 1920).
    void finishTile(const std::uint8_t* bytes, const PixelRect& rect) const {
        if (!output.image) return;
        const std::size_t rowBytes = static_cast<std::size_t>(rect.x1 - rect.x0) * 3;
        for (int y = rect.y0; y < rect.y1; ++y)
            streamCopy(output.image->at(rect.x0, y), bytes + (y - rect.y0) * kTileSize * 3,
                       rowBytes);
        _mm_sfence();  // the streaming stores are ordered before the tile's task ends
    }
};

// The back end of a frame: every tile, with every object's triangles in draw order.
template <class Shader>
void drawTiles(const std::vector<TiledDraw<Shader>>& draws, FrameTarget& target,
               const TileOutput& output) {
    constexpr int K = Shader::kVaryingCount;
    StageTimer timer(target.stats.rasterMs);
    const TileGrid grid(target.width, target.height);
    const TileWriter writer(output, target);
    std::vector<std::uint64_t> covered(grid.count(), 0);
    parallelFor(grid.count(), target.threads, [&](int tile) {
        const int tx = (tile % grid.columns) * kTileSize, ty = (tile / grid.columns) * kTileSize;
        const PixelRect rect{tx, ty, std::min(tx + kTileSize, target.width),
                             std::min(ty + kTileSize, target.height)};
        const int rectWidth = rect.x1 - rect.x0;
        // The tile's entries over every bin: the triangles whose bounding boxes touch it.
        std::size_t entries = 0;
        for (const TiledDraw<Shader>& draw : draws)
            for (const BinnedRange& range : draw.workspace->ranges)
                entries += range.binStart[tile + 1] - range.binStart[tile];
        if (entries == 0) {
            writer.writeEmptyTile(rect);
            return;
        }
        // On the heap, made on a thread's first tile and left uninitialised: as a thread_local
        // object it was part of every thread's static TLS block, which the C library clears
        // when it starts a thread, 800 KB of page faults for each (the whole `shadelab render`
        // process took 44 ms instead of 35). On one huge page (HugePageAllocator) rather than
        // some 150 pages of 4 KiB a thread: a whole render of the bunny makes 690 page faults
        // instead of 839 and takes 0.7 ms less.
        struct FreeBuffers {
            void operator()(TileBuffers* b) const {
                HugePageAllocator<TileBuffers>().deallocate(b, 1);
            }
        };
        thread_local std::unique_ptr<TileBuffers, FreeBuffers> ownBuffers;
        if (!ownBuffers) ownBuffers.reset(HugePageAllocator<TileBuffers>().allocate(1));
        TileBuffers& buffers = *ownBuffers;
        auto index = [&](int x, int y) { return (y - ty) * kTileSize + (x - tx); };
        // Only the rows of this tile are cleared: edge tiles are smaller.
        for (int y = rect.y0; y < rect.y1; ++y)
            std::fill_n(buffers.depth + index(rect.x0, y), rectWidth, 1.0f);
        // Calls visit(object, workspace, range, triangle) for the tile's triangles in draw
        // order. They are listed first, object by object and range by range, so that the
        // prefetches below run ahead across the bins: a dense mesh's tile gathers its triangles
        // from many short bins (the bunny's from 12 ranges), and prefetching within each bin
        // left the first records of every one to miss.
        struct BinnedTriangle {
            const TileTriangle* triangle;
            const BinnedRange* range;
            std::size_t object;
        };
        thread_local std::vector<BinnedTriangle> listed;
        auto forEachBinnedTriangle = [&](auto&& visit) {
            listed.clear();
            // Room for them all at once: grown by doubling, a first frame's list was copied into
            // fresh pages again and again.
            listed.reserve(entries);
            for (std::size_t object = 0; object < draws.size(); ++object) {
                const TriangleStore& store = draws[object].workspace->triangles;
                for (const BinnedRange& range : draws[object].workspace->ranges)
                    for (std::uint32_t i = range.binStart[tile], end = range.binStart[tile + 1];
                         i < end; ++i)
                        listed.push_back({&store[range.order[i]], &range, object});
            }
            const std::size_t count = listed.size();
            // The triangles were written by the front end in mesh order and are read here in
            // tile order, mostly from memory: ask for both cache lines of the record of a
            // triangle a few ahead and, once that record is in, for its vertices' varyings,
            // which the kernel reads first. The first records are asked for all at once, so
            // that their misses overlap (waited for one by one, they made bunny frames 2% slower).
            constexpr std::size_t kRecordsAhead = 16, kVaryingsAhead = 8;
            auto prefetchRecord = [&](std::size_t i) {
                const char* record = reinterpret_cast<const char*>(listed[i].triangle);
                __builtin_prefetch(record);
                __builtin_prefetch(record + sizeof(TileTriangle) - 1);
            };
            for (std::size_t i = 0; i < std::min(count, kRecordsAhead); ++i) prefetchRecord(i);
            for (std::size_t i = 0; i < count; ++i) {
                if (i + kRecordsAhead < count) prefetchRecord(i + kRecordsAhead);
                if constexpr (K > 0)
                    if (i + kVaryingsAhead < count) {
                        const BinnedTriangle& soon = listed[i + kVaryingsAhead];
                        const float* varyings = varyingsOf(*soon.triangle, *soon.range,
                                                           draws[soon.object].workspace->vertices);
                        for (int k = 0; k < 3; ++k)
                            __builtin_prefetch(varyings + soon.triangle->varyingOffset[k]);
                    }
                const BinnedTriangle& b = listed[i];
                visit(b.object, *draws[b.object].workspace, *b.range, *b.triangle);
            }
        };
        // Counted in locals: an increment through covered[tile] in the pixel loop is a store
        // the compiler cannot keep in a register.
        std::uint64_t coveredHere = 0;
        if constexpr (kShadedWhileCovered<Shader>) {
            // Each pixel that passes the depth test takes its colour at once, as in the
            // reference rasterizer. A flat or Gouraud colour is a few operations, so colouring
            // the pixels that a later triangle overdraws (under 1% on a closed mesh) costs less
            // than a visibility buffer's second pass over the tile.
            const TileColourTarget colourTarget{
                buffers.depth,
                {buffers.colour[0], buffers.colour[1], buffers.colour[2]},
                tx,
                ty,
                kTileSize};
            forEachBinnedTriangle([&](std::size_t, const TiledWorkspace& workspace,
                                      const BinnedRange& range, const TileTriangle& t) {
                TriangleColours colours;
                if constexpr (std::is_same_v<Shader, FlatShader>) {
                    colours.constant = true;
                    for (int c = 0; c < 3; ++c) colours.constantColour[c] = t.faceColour[c];
                } else {
                    // GouraudShader::pixel: the back colour (varyings 3-5) for a back face,
                    // else the front one.
                    const float* varyings =
                        varyingsOf(t, range, workspace.vertices) + (t.backFace ? 3 : 0);
                    for (int k = 0; k < 3; ++k) colours.vertex[k] = varyings + t.varyingOffset[k];
                    colours.mode = target.weights;
                }
                coveredHere += rasterizeColourInTile(t.setup, rect, colourTarget, colours);
            });
            writer.writeColourPlanes(buffers.bytes, rect, buffers.depth, buffers.colour);
        } else {
            // Phong: the kernel appends each pixel that passes, with its interpolated position
            // and normal, to a stream, lit where it lies in the order the pixels
            // passed (so a pixel that a later triangle overdraws takes the later colour),
            // whichever triangles of one object (one material) they belong to.
            PixelStream stream{buffers.streamPixel, {}, 0};
            for (int v = 0; v < PixelStream::kVaryings; ++v)
                stream.varyings[v] = buffers.streamVaryings[v];
            const TileStreamTarget streamTarget{buffers.depth, tx, ty, kTileSize, &stream};
            const IlluminateStreamFn illuminate = illuminateStreamForThisCpu();
            std::size_t streamObject = 0;
            // Lit where the stream lies, each colour stored at its pixel in the stream's order.
            auto lightStream = [&] {
                const IlluminationStream points{
                    {stream.varyings[0], stream.varyings[1], stream.varyings[2]},
                    {stream.varyings[3], stream.varyings[4], stream.varyings[5]},
                    stream.pixel,
                    stream.count,
                    {buffers.colour[0], buffers.colour[1], buffers.colour[2]}};
                illuminate(*draws[streamObject].shader->lighting, points);
                stream.count = 0;
            };
            forEachBinnedTriangle([&](std::size_t object, const TiledWorkspace& workspace,
                                      const BinnedRange& range, const TileTriangle& t) {
                if (stream.count > 0 && (object != streamObject || stream.count > kStreamFlush))
                    lightStream();
                streamObject = object;
                const float* varyings = varyingsOf(t, range, workspace.vertices);
                TriangleVaryings v;
                for (int k = 0; k < 3; ++k) v.vertex[k] = varyings + t.varyingOffset[k];
                v.mode = target.weights;
                v.negateNormal = t.backFace && draws[object].shader->twoSided;
                coveredHere += rasterizeVaryingsInTile(t.setup, rect, streamTarget, v);
            });
            if (stream.count > 0) lightStream();
            writer.writeColourPlanes(buffers.bytes, rect, buffers.depth, buffers.colour);
        }
        writer.finishTile(buffers.bytes, rect);
        covered[tile] = coveredHere;
    });
    for (int tile = 0; tile < grid.count(); ++tile) {
        target.stats.pixelsCovered += covered[tile];
        target.stats.pixelsShaded += covered[tile];  // each pixel is shaded as it passes
    }
}

}  // namespace shadelab::detail
