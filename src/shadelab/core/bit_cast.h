// shadelab::bitCast, std::bit_cast for toolchains whose standard library lacks it (Emscripten's
// libc++ 13). Both compilers' std::bit_cast is this builtin, so the code is the same.
#pragma once

#include <type_traits>

// Vector types pass through bitCast only inline, so the note that their ABI depends on -mavx does
// not apply (as in core/simd.h).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace shadelab {

template <class To, class From>
constexpr To bitCast(const From& from) noexcept {
    static_assert(sizeof(To) == sizeof(From), "bitCast: the two types differ in size");
    static_assert(std::is_trivially_copyable_v<To> && std::is_trivially_copyable_v<From>);
    return __builtin_bit_cast(To, from);
}

}  // namespace shadelab
