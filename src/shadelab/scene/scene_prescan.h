// A scan of scene-file text before toml++ parses it. toml++ 3.3 (Debian 12's) reaches
// __builtin_unreachable, undefined behaviour, when it asks whether certain non-ASCII characters
// are whitespace (toml++ issues 190 and 295, fixed upstream after 3.3); this scan refuses such
// characters first, where toml++ would meet them, with their position.
#pragma once

#include <string>
#include <string_view>

namespace shadelab::detail {

// Throws Error(Input) "PATH:LINE:COLUMN: the character U+00B0 is not allowed here: ..." for a
// character toml++ must not see; returns when text is safe to give to toml++.
void preScanToml(std::string_view text, const std::string& path);

}  // namespace shadelab::detail
