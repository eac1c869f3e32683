// shadelab::AtomicRef, the part of std::atomic_ref the renderer uses (relaxed loads and stores of
// a plain object), for standard libraries without it (Emscripten's libc++ 13). The builtins are
// those libstdc++'s std::atomic_ref calls, so the code is the same.
#pragma once

#include <atomic>
#include <type_traits>

namespace shadelab {

template <class T>
class AtomicRef {
    static_assert(std::is_trivially_copyable_v<T> && sizeof(T) <= sizeof(void*));

public:
    explicit AtomicRef(T& object) noexcept : object_(&object) {}
    T load(std::memory_order order = std::memory_order_seq_cst) const noexcept {
        return __atomic_load_n(object_, toBuiltin(order));
    }
    void store(T value, std::memory_order order = std::memory_order_seq_cst) const noexcept {
        __atomic_store_n(object_, value, toBuiltin(order));
    }

private:
    static constexpr int toBuiltin(std::memory_order order) noexcept {
        switch (order) {
            case std::memory_order_relaxed:
                return __ATOMIC_RELAXED;
            case std::memory_order_consume:
                return __ATOMIC_CONSUME;
            case std::memory_order_acquire:
                return __ATOMIC_ACQUIRE;
            case std::memory_order_release:
                return __ATOMIC_RELEASE;
            case std::memory_order_acq_rel:
                return __ATOMIC_ACQ_REL;
            default:
                return __ATOMIC_SEQ_CST;
        }
    }
    T* object_;
};

}  // namespace shadelab
