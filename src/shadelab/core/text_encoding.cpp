// Byte-order marks and UTF-16 detection (text_encoding.h).
#include "shadelab/core/text_encoding.h"

#include <algorithm>
#include <cstddef>

#include "shadelab/core/error.h"

namespace shadelab {

std::string_view withoutUtf8ByteOrderMark(std::string_view text) {
    if (text.starts_with(kUtf8ByteOrderMark)) text.remove_prefix(kUtf8ByteOrderMark.size());
    return text;
}

bool looksLikeUtf16(std::string_view bytes) {
    if (bytes.starts_with("\xFF\xFE") || bytes.starts_with("\xFE\xFF")) return true;
    // Enough code units to tell text from a binary header, few enough that a non-ASCII
    // character (no NUL byte in its unit) rarely falls inside them.
    constexpr std::size_t kUnitsLooked = 32;
    const std::size_t units = std::min(bytes.size() / 2, kUnitsLooked);
    if (units < 2) return false;
    bool littleEndian = true, bigEndian = true;
    for (std::size_t k = 0; k < units; ++k) {
        const bool lowZero = bytes[2 * k] == '\0', highZero = bytes[2 * k + 1] == '\0';
        littleEndian = littleEndian && !lowZero && highZero;
        bigEndian = bigEndian && lowZero && !highZero;
    }
    return littleEndian || bigEndian;
}

void rejectUtf16(std::string_view bytes, const std::string& path) {
    if (looksLikeUtf16(bytes)) {
        throwInputError(locate(path, 0, "UTF-16 text; save it as UTF-8 or ASCII"));
    }
}

}  // namespace shadelab
