// The gallery as its users see it: every figure's composed image is pixel for pixel the one
// that the gallery made before its figures became data files (scenes/gallery/*.sheet.toml).
// tests/data/golden/gallery/exact.txt holds, per figure, the size and the FNV-1a hash of the
// pixels of the figure as the code before the move composed it; the golden PNGs beside it are
// compared with a tolerance and cannot catch a changed label or a moved panel.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "gallery/gallery_test_support.h"

namespace shadelab {
namespace {

std::string pixelHash(const Image& image) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint8_t byte : image.pixels) h = (h ^ byte) * 1099511628211ull;
    for (std::uint8_t byte : image.alpha) h = (h ^ byte) * 1099511628211ull;
    char text[32];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

TEST(GalleryIdentity, EveryFigureIsPixelIdenticalToTheGalleryBeforeTheDataFiles) {
    std::ifstream in(std::string(SHADELAB_TEST_DATA_DIR) + "/golden/gallery/exact.txt");
    ASSERT_TRUE(in) << "missing tests/data/golden/gallery/exact.txt";
    std::map<std::string, std::pair<std::string, std::string>> expected;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string name, size, hash;
        fields >> name >> size >> hash;
        expected[name] = {size, hash};
    }
    bool haveBunny = std::filesystem::exists("/usr/share/glmark2/models/bunny.obj");
    std::size_t checked = 0;
    for (const FigureSpec& spec : galleryFigures(testing::galleryOptions().scenesDir)) {
        if (spec.name == "05_terms" && !haveBunny) continue;
        ASSERT_TRUE(expected.count(spec.name)) << spec.name;
        Image image = composeFigure(spec.make(testing::galleryOptions()));
        EXPECT_EQ(sizeText(image), expected[spec.name].first) << spec.name;
        EXPECT_EQ(pixelHash(image), expected[spec.name].second) << spec.name;
        ++checked;
    }
    EXPECT_GE(checked, 11u);
}

}  // namespace
}  // namespace shadelab
