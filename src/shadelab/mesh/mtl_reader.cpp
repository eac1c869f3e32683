// MTL parsing: one statement per line, like OBJ, through the readers' shared scanner.
#include "shadelab/mesh/mtl_reader.h"

#include <filesystem>

#include "shadelab/mesh/reader_support.h"

namespace shadelab {

namespace {

using detail::quoteToken;
using detail::TextScanner;
using detail::throwAtLine;

// "Kd r g b" or "Kd grey" (the specification lets g and b default to r).
Vec3 readColour(TextScanner& scanner, std::string_view keyword, const std::string& path) {
    float values[3];
    int count = 0;
    while (count < 3 && scanner.nextFloat(values[count])) ++count;
    if (!scanner.atLineEnd() || count == 2) {
        std::string_view token = scanner.nextToken();
        throwAtLine(path, scanner.line(),
                    std::string(keyword) + " needs 1 or 3 numbers (r g b)" +
                        (token.empty() ? std::string() : ", got " + quoteToken(token)));
    }
    if (count == 0)
        throwAtLine(path, scanner.line(), std::string(keyword) + " needs 1 or 3 numbers (r g b)");
    if (count == 1) return {values[0], values[0], values[0]};
    return {values[0], values[1], values[2]};
}

}  // namespace

std::vector<MeshMaterial> readMtl(std::string_view text, const std::string& path) {
    std::vector<MeshMaterial> materials;
    TextScanner scanner(text, '#');
    while (!scanner.atEnd()) {
        std::string_view keyword = scanner.nextToken();
        if (keyword == "newmtl") {
            // Blender writes "newmtl " for a material without a name, and "usemtl " for it.
            materials.emplace_back().name = std::string(detail::materialName(scanner));
        } else if (keyword == "Ka" || keyword == "Kd" || keyword == "Ks" || keyword == "Ke" ||
                   keyword == "Ns") {
            if (materials.empty())
                throwAtLine(path, scanner.line(),
                            std::string(keyword) + " before the first newmtl");
            MeshMaterial& m = materials.back();
            if (keyword == "Ns") {
                float n;
                if (!scanner.nextFloat(n) || !scanner.atLineEnd())
                    throwAtLine(path, scanner.line(), "Ns needs one number (the exponent)");
                m.shininess = n;
                m.hasShininess = true;
            } else {
                Vec3 c = readColour(scanner, keyword, path);
                switch (keyword[1]) {
                    case 'a':
                        m.ambient = c, m.hasAmbient = true;
                        break;
                    case 'd':
                        m.diffuse = c, m.hasDiffuse = true;
                        break;
                    case 's':
                        m.specular = c, m.hasSpecular = true;
                        break;
                    default:
                        m.emission = c, m.hasEmission = true;
                        break;
                }
            }
        }
        // Anything else (maps, illum, d, Tr, Ni, Tf, ...) does not reach this renderer's model.
        scanner.skipLine();
    }
    return materials;
}

std::string_view detail::materialName(TextScanner& scanner) {
    const char* begin = scanner.cursor();
    const char* end = begin;
    while (end != scanner.end() && *end != '\n' && *end != '#') ++end;
    scanner.advanceTo(end);
    while (end != begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r')) --end;
    return {begin, static_cast<std::size_t>(end - begin)};
}

std::string mtlPathFor(const std::string& objPath, std::string_view name) {
    std::filesystem::path file(name);
    if (file.is_absolute()) return file.string();
    return (std::filesystem::path(objPath).parent_path() / file).string();
}

}  // namespace shadelab
