// The URL fragment <-> render arguments (see render_fragment.h).
#include "shadelab/scene/render_fragment.h"

#include "shadelab/core/error.h"
#include "shadelab/scene/parameter_table.h"

namespace shadelab {

namespace {

// What encodeURIComponent leaves, plus the characters a fragment allows that render options are
// made of (the page's state.js encodes alike, so both write the same link). '=' is one: a part
// is split at its first '=', and a name never holds one.
bool keptAsIs(unsigned char c) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) return true;
    return std::string_view("-_.!~*'(),:/@=").find(static_cast<char>(c)) != std::string_view::npos;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

[[noreturn]] void failUsage(const std::string& message) {
    throw Error(ErrorKind::Usage, "link: " + message);
}

// True when the flag ("--ks") takes its value as the next argument when written without '='.
bool takesValue(std::string_view flag) {
    if (flag == "--scene") return true;
    const Parameter* parameter = findParameterByFlag(flag);
    return parameter && !parameter->bareFlag;
}

}  // namespace

std::string encodeFragmentValue(std::string_view text) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        auto c = static_cast<unsigned char>(ch);
        if (keptAsIs(c)) {
            out += ch;
        } else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    return out;
}

std::string decodeFragmentValue(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out += text[i];
            continue;
        }
        int high = i + 1 < text.size() ? hexDigit(text[i + 1]) : -1;
        int low = i + 2 < text.size() ? hexDigit(text[i + 2]) : -1;
        if (high < 0 || low < 0)
            failUsage("'%' must be followed by two hex digits in '" + std::string(text) + "'");
        out += static_cast<char>(high * 16 + low);
        i += 2;
    }
    return out;
}

std::vector<std::string> renderArgsFromFragment(std::string_view fragment) {
    if (!fragment.empty() && fragment.front() == '#') fragment.remove_prefix(1);
    std::vector<std::string> args;
    while (!fragment.empty()) {
        std::size_t end = fragment.find('&');
        std::string_view part = fragment.substr(0, end);
        fragment = end == std::string_view::npos ? std::string_view{} : fragment.substr(end + 1);
        if (part.empty()) continue;
        std::size_t equals = part.find('=');
        std::string name = decodeFragmentValue(part.substr(0, equals));
        if (name.empty()) failUsage("an option with no name in '" + std::string(part) + "'");
        if (equals == std::string_view::npos) {
            // Else "--ks" would take the next argument as its value on the way back.
            if (takesValue("--" + name))
                failUsage("'" + name + "' needs a value: " + name + "=VALUE");
            args.push_back("--" + name);
            continue;
        }
        std::string value = decodeFragmentValue(part.substr(equals + 1));
        if (name == "mesh") {
            if (!value.empty() && value.front() == '-')
                failUsage("mesh '" + value + "' starts with '-'");
            args.push_back(value);
        } else {
            args.push_back("--" + name + "=" + value);
        }
    }
    return args;
}

std::string fragmentFromRenderArgs(const std::vector<std::string>& args) {
    std::string fragment;
    auto add = [&](std::string_view name, const std::string* value) {
        if (!fragment.empty()) fragment += '&';
        fragment += encodeFragmentValue(name);
        if (value) fragment += "=" + encodeFragmentValue(*value);
    };
    bool positional = false;  // after "--", every argument is a MESH
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "--" && !positional) {
            positional = true;
            continue;
        }
        if (positional || arg.empty() || arg.front() != '-') {
            add("mesh", &arg);
            continue;
        }
        if (arg.size() < 3 || arg[1] != '-')
            failUsage("'" + arg + "' has no place in a link (give options as --name=value)");
        std::size_t equals = arg.find('=');
        if (equals != std::string::npos) {
            std::string value = arg.substr(equals + 1);
            add(std::string_view(arg).substr(2, equals - 2), &value);
        } else if (takesValue(arg)) {
            if (i + 1 >= args.size()) failUsage(arg + " needs a value");
            add(std::string_view(arg).substr(2), &args[++i]);
        } else {
            add(std::string_view(arg).substr(2), nullptr);
        }
    }
    return fragment;
}

}  // namespace shadelab
