// The mesh files of Debian's assimp-testmodels and openscad-testing-data (installed by
// scripts/setup.sh): meshes nobody here wrote, for tests that run over all of them.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

namespace shadelab::testing {

// Every .obj .ply .stl .off file (any case) under the packages' folders, sorted; empty when
// neither package is installed.
inline std::vector<std::filesystem::path> packagedMeshFiles() {
    std::vector<std::filesystem::path> files;
    for (const char* root : {"/usr/share/assimp", "/usr/share/openscad"}) {
        std::error_code ec;
        if (!std::filesystem::exists(root, ec)) continue;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(root, ec)) {
            if (!entry.is_regular_file()) continue;
            std::string extension = entry.path().extension().string();
            std::transform(extension.begin(), extension.end(), extension.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            if (extension == ".obj" || extension == ".ply" || extension == ".stl" ||
                extension == ".off")
                files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace shadelab::testing
