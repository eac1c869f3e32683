// The encodings a text file may arrive in, as far as the readers need to know: editors on
// Windows start UTF-8 files with a byte-order mark, and may save UTF-16, which no format read
// here is written in.
#pragma once

#include <string>
#include <string_view>

namespace shadelab {

// U+FEFF in UTF-8. At the start of a file it says only "this is UTF-8", never part of the text.
inline constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

// text without the UTF-8 byte-order mark it may start with.
std::string_view withoutUtf8ByteOrderMark(std::string_view text);

// True when bytes start with a UTF-16 byte-order mark (FF FE or FE FF) or, without one, have a
// NUL in every other byte of their first few dozen (ASCII text saved as UTF-16): no text format
// read here holds a NUL, so such a file cannot be read as one.
bool looksLikeUtf16(std::string_view bytes);

// Throws Error(ErrorKind::Input) "path: UTF-16 text; save it as UTF-8 or ASCII" when
// looksLikeUtf16(bytes).
void rejectUtf16(std::string_view bytes, const std::string& path);

}  // namespace shadelab
