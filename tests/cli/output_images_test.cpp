// `shadelab render` with a transparent background and with data images beside the
// colour image: the files written, their bytes, and the usage errors that write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

struct RunResult {
    int exitCode = -1;
    std::string err;
};

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class OutputImages : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("shadelab_outputs_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    RunResult run(const std::string& args) {
        std::string command = std::string("'") + SHADELAB_CLI_PATH + "' " + args + " 2> '" +
                              (dir_ / "stderr").string() + "'";
        int status = std::system(command.c_str());
        RunResult r;
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        r.err = slurp(dir_ / "stderr");
        return r;
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
};

TEST_F(OutputImages, ATransparentBackgroundWritesAnRgbaPng) {
    RunResult r = run("render sphere:16:32 --size 40x30 --ssaa 4 --background 0,0,0,0 -o '" +
                      path("a.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string bytes = slurp(path("a.png"));
    ASSERT_GT(bytes.size(), 26u);
    EXPECT_EQ(bytes[24], 8);  // IHDR bit depth
    EXPECT_EQ(bytes[25], 6);  // IHDR colour type: RGBA
    Image image = readPng(path("a.png"));
    ASSERT_EQ(image.alpha.size(), 40u * 30u);
    EXPECT_EQ(image.alpha[0], 0);
    EXPECT_EQ(image.alpha[15 * 40 + 20], 255);
}

TEST_F(OutputImages, AnOpaqueFourthComponentGivesTheSameBytesAsThreeComponents) {
    ASSERT_EQ(
        run("render sphere:8:16 --size 32x24 --background 0.2,0.3,0.4 -o '" + path("3.png") + "'")
            .exitCode,
        0);
    ASSERT_EQ(
        run("render sphere:8:16 --size 32x24 --background 0.2,0.3,0.4,1 -o '" + path("4.png") + "'")
            .exitCode,
        0);
    EXPECT_EQ(slurp(path("3.png")), slurp(path("4.png")));
    EXPECT_EQ(slurp(path("3.png"))[25], 2);  // RGB
}

TEST_F(OutputImages, ATransparentBackgroundIsRefusedForJpegAndPpmAndWritesNothing) {
    for (const char* name : {"a.jpg", "a.ppm"}) {
        RunResult r =
            run("render sphere:8:16 --size 32x24 --background 0,0,0,0.5 -o '" + path(name) + "'");
        EXPECT_EQ(r.exitCode, 2) << name;
        EXPECT_NE(r.err.find("--background"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(std::string(name) == "a.jpg" ? "JPEG" : "PPM"), std::string::npos)
            << r.err;
        EXPECT_FALSE(fs::exists(path(name))) << name;
    }
}

TEST_F(OutputImages, ASceneFileBackgroundOfFourComponentsIsTransparent) {
    std::ofstream(path("s.toml")) << "[output]\nsize = [24, 24]\nbackground = [1, 1, 1, 0.5]\n"
                                     "[[object]]\nmesh = \"sphere:8:16\"\n";
    ASSERT_EQ(run("render --scene '" + path("s.toml") + "' -o '" + path("s.png") + "'").exitCode,
              0);
    Image image = readPng(path("s.png"));
    ASSERT_FALSE(image.alpha.empty());
    EXPECT_EQ(image.alpha[0], 128);
    EXPECT_EQ(image.pixels[0], 255);
}

TEST_F(OutputImages, AnOpacityOutsideZeroToOneIsAUsageError) {
    RunResult r = run("render sphere:8:16 --background 0,0,0,2 -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("opacity"), std::string::npos) << r.err;
}

// The header of a .npy file (format 1.0) and the offset of its data.
struct NpyHeader {
    std::string dict;
    std::size_t dataOffset = 0;
};

NpyHeader parseNpy(const std::string& bytes) {
    EXPECT_GE(bytes.size(), 10u);
    EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
    EXPECT_EQ(bytes[6], 1);
    EXPECT_EQ(bytes[7], 0);
    const std::size_t length =
        static_cast<unsigned char>(bytes[8]) |
        (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    EXPECT_EQ((10 + length) % 64, 0u);  // the data aligned as numpy writes them
    EXPECT_EQ(bytes[10 + length - 1], '\n');
    return {bytes.substr(10, length), 10 + length};
}

TEST_F(OutputImages, DepthNormalAndObjectIdAreNpyArraysOfTheImageSize) {
    // A plane facing the camera 2.5 away, filling the image.
    std::ofstream(path("plane.obj"))
        << "v -9 -9 0\nv 9 -9 0\nv 9 9 0\nv -9 9 0\nf 1 2 3\nf 1 3 4\n";
    RunResult r = run("render '" + path("plane.obj") +
                      "' --eye 0,0,2.5 --target 0,0,0 --size 20x10 --ssaa 2 --depth '" +
                      path("d.npy") + "' --normal '" + path("n.npy") + "' --object-id '" +
                      path("o.npy") + "' -o '" + path("c.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string depth = slurp(path("d.npy"));
    NpyHeader h = parseNpy(depth);
    EXPECT_NE(h.dict.find("'descr': '<f4'"), std::string::npos) << h.dict;
    EXPECT_NE(h.dict.find("'fortran_order': False"), std::string::npos) << h.dict;
    EXPECT_NE(h.dict.find("'shape': (10, 20)"), std::string::npos) << h.dict;
    ASSERT_EQ(depth.size(), h.dataOffset + 200 * 4);
    for (int i = 0; i < 200; ++i) {
        float d;
        std::memcpy(&d, depth.data() + h.dataOffset + 4 * i, 4);
        ASSERT_NEAR(d, 2.5f, 1e-5f) << i;
    }
    const std::string normal = slurp(path("n.npy"));
    h = parseNpy(normal);
    EXPECT_NE(h.dict.find("'shape': (10, 20, 3)"), std::string::npos) << h.dict;
    ASSERT_EQ(normal.size(), h.dataOffset + 200 * 12);
    float n[3];
    std::memcpy(n, normal.data() + h.dataOffset + 12 * (5 * 20 + 10), 12);
    EXPECT_NEAR(n[2], 1.0f, 1e-6f);
    const std::string ids = slurp(path("o.npy"));
    h = parseNpy(ids);
    EXPECT_NE(h.dict.find("'descr': '<i4'"), std::string::npos) << h.dict;
    ASSERT_EQ(ids.size(), h.dataOffset + 200 * 4);
    EXPECT_EQ(ids.substr(h.dataOffset, 4), std::string(4, '\0'));  // object 0
}

TEST_F(OutputImages, NumpyLoadsTheNpyDataImages) {
    RunResult r =
        run("render sphere:12:24 --size 30x20 --depth '" + path("d.npy") + "' --normal '" +
            path("n.npy") + "' --object-id '" + path("o.npy") + "' -o '" + path("c.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string check =
        "import numpy as np, sys; d = np.load(sys.argv[1]); n = np.load(sys.argv[2]); "
        "o = np.load(sys.argv[3]); "
        "assert d.shape == (20, 30) and d.dtype == np.float32, d.shape; "
        "assert n.shape == (20, 30, 3) and n.dtype == np.float32; "
        "assert o.shape == (20, 30) and o.dtype == np.int32; "
        "assert np.isinf(d[0, 0]) and o[0, 0] == -1 and o[10, 15] == 0; "
        "assert ((o >= 0) == np.isfinite(d)).all(); "
        "assert abs(np.linalg.norm(n[10, 15]) - 1) < 1e-5";
    const std::string command = "/usr/bin/python3 -c '" + check + "' '" + path("d.npy") + "' '" +
                                path("n.npy") + "' '" + path("o.npy") + "' 2> '" + path("py.err") +
                                "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << slurp(path("py.err"));
}

TEST_F(OutputImages, PngDataImagesAreSixteenBitWithTheDepthRangeInATextChunk) {
    RunResult r =
        run("render sphere:32:64 --size 31x21 --near 0.5 --far 20 --eye 0,0,4 "
            "--target 0,0,0 --depth '" +
            path("d.png") + "' --normal '" + path("n.png") + "' --object-id '" + path("o.png") +
            "' -o '" + path("c.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string depth = slurp(path("d.png"));
    EXPECT_EQ(depth[24], 16);  // bit depth
    EXPECT_EQ(depth[25], 0);   // grey
    EXPECT_NE(depth.find(std::string("tEXtnear\0", 9) + "0.5"), std::string::npos);
    EXPECT_NE(depth.find(std::string("tEXtfar\0", 8) + "20"), std::string::npos);
    const std::string ids = slurp(path("o.png"));
    EXPECT_EQ(ids[24], 16);
    EXPECT_EQ(ids[25], 0);
    const std::string normal = slurp(path("n.png"));
    EXPECT_EQ(normal[24], 8);
    EXPECT_EQ(normal[25], 2);  // RGB
    Image n = readPng(path("n.png"));
    EXPECT_EQ(n.pixels[0], 0);  // the background is black
    // The centre pixel faces the viewer: (0, 0, 1) * 0.5 + 0.5, to the tessellation.
    const std::uint8_t* centre = &n.pixels[3 * (10 * 31 + 15)];
    EXPECT_NEAR(centre[0], 128, 3);
    EXPECT_NEAR(centre[1], 128, 3);
    EXPECT_GE(centre[2], 254);
}

TEST_F(OutputImages, ADataImageOfAnUnknownFormatIsAUsageErrorThatWritesNothing) {
    for (const char* option : {"--depth", "--normal", "--object-id"}) {
        RunResult r = run(std::string("render sphere:8:16 --size 16x16 ") + option + " '" +
                          path("x.exr") + "' -o '" + path("c.png") + "'");
        EXPECT_EQ(r.exitCode, 2) << option;
        EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("x.exr")));
        EXPECT_FALSE(fs::exists(path("c.png")));
    }
}

TEST_F(OutputImages, DataImagesFollowLinksAndKeepAFilesModeAsTheColourImageDoes) {
    std::ofstream(path("target.npy")) << "old";
    fs::create_symlink(path("target.npy"), path("link.npy"));
    std::ofstream(path("ids.png")) << "old";
    fs::permissions(path("ids.png"),
                    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    RunResult r = run("render sphere:8:16 --size 16x16 --depth '" + path("link.npy") +
                      "' --object-id '" + path("ids.png") + "' -o '" + path("c.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(path("link.npy")));
    EXPECT_EQ(slurp(path("target.npy")).substr(0, 6), "\x93NUMPY");
    EXPECT_EQ(fs::status(path("ids.png")).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(slurp(path("ids.png")).substr(1, 3), "PNG");
}

TEST_F(OutputImages, ASceneFileNamesItsDataImages) {
    std::ofstream(path("s.toml")) << "[output]\nsize = [16, 12]\ndepth = \"" << path("d.npy")
                                  << "\"\nobject_id = \"" << path("o.png")
                                  << "\"\n[[object]]\nmesh = \"sphere:8:16\"\n";
    RunResult r = run("render --scene '" + path("s.toml") + "' -o '" + path("c.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(path("d.npy")));
    EXPECT_TRUE(fs::exists(path("o.png")));
    EXPECT_FALSE(fs::exists(path("n.npy")));
}

}  // namespace
}  // namespace shadelab
