// Streaming stores for what the tiled pipeline writes once and does not read back soon: the
// triangle records (only the back end reads them) and the image's rows.
#pragma once

#include <emmintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace shadelab::detail {

// Copies n bytes (a multiple of 16) to dst (16-byte aligned) with streaming stores, which skip
// reading each destination cache line first. The caller fences (_mm_sfence) before another
// thread may read dst.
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

}  // namespace shadelab::detail
