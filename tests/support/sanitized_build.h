// Whether the tests run sanitized. No test bounds its own time: speed belongs to bench/.
#pragma once

namespace shadelab::testing {

// Sanitizer builds reserve terabytes of address space for their shadow memory, so a limit on it
// cannot be used there (nor do their times and peak memory mean what they mean in a release
// build).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif
#else
constexpr bool kSanitizedBuild = false;
#endif

}  // namespace shadelab::testing
