// Whether the tests run sanitized, and how much looser their time bounds are then.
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

// Time bounds in these tests catch hangs and quadratic work, not speed; a sanitized process
// runs several times slower (and starts slower), so its bounds are this much looser.
constexpr double kTimeBoundScale = kSanitizedBuild ? 5.0 : 1.0;

}  // namespace shadelab::testing
