// The render options written as a URL fragment, the page's state and a shared link:
// "#shading=flat&mesh=sphere:8:16&ks=0.8". Each `name=value` is the `shadelab render` flag
// `--name=value`, except `mesh`, the MESH argument (a path or a primitive), and `scene`, which is
// `--scene=FILE`; a name without `=` is a bare flag (`srgb` is `--srgb`). Names may repeat
// (`light`) and keep their order. Values are the CLI's text, percent-encoded as JavaScript's
// encodeURIComponent does (%XX, uppercase hex) except that `,` `:` `/` `@` `=` stay as they are,
// so "0.2,0.4,1", "sphere:8:16", "files/bunny.obj" and a light's "position=1,2,3" stay readable
// (a part is split at its first '='); `&`, `#`, `%`, `+` and spaces are always encoded. Decoding
// takes %XX in either case and leaves `+` a plus (a fragment is not a form).
//
// The page's state.js follows the same rules; the viewer, the module and the exercises use these.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// The render arguments of a fragment (a leading '#' is skipped; "" gives no arguments), in the
// fragment's order: `mesh=X` gives the argument X, `name=value` gives "--name=value", `name`
// gives "--name". Empty parts ("a=1&&b=2") are skipped. Nothing is checked against the parameter
// table here (parseRenderArgs does that) except that a name without '=' must not be a flag that
// takes a value. Throws Error(Usage) for that, a bad %-escape, an empty name or a mesh value
// that starts with '-' (it would read as an option).
std::vector<std::string> renderArgsFromFragment(std::string_view fragment);

// The fragment of render arguments (without the '#'). Takes what renderArgsFromFragment gives
// and also "--name value" (the flag and its value as two arguments, for a flag of the parameter
// table that is not a bare flag, or --scene): renderArgsFromFragment(fragmentFromRenderArgs(a))
// is `a` with every flag joined to its value by '=', and fragmentFromRenderArgs of a
// renderArgsFromFragment(f) is f re-encoded (the same text for a fragment this wrote). After
// "--" (the end of the options, as the batch's jobs write before a mesh path) every argument is
// a MESH, written `mesh=`; renderArgsFromFragment gives it without the "--". Throws
// Error(Usage) for a short option ("-o") or a "--name value" whose value is missing.
std::string fragmentFromRenderArgs(const std::vector<std::string>& args);

// One value percent-encoded and decoded by the rules above (decode throws Error(Usage) for a
// '%' not followed by two hex digits).
std::string encodeFragmentValue(std::string_view text);
std::string decodeFragmentValue(std::string_view text);

}  // namespace shadelab
