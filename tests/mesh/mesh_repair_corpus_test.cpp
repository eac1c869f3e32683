// mesh repair on every mesh file of Debian's assimp-testmodels and openscad-testing-data that
// the readers accept: no count of `mesh check` gets worse, a second repair changes nothing, and
// the repaired mesh written as OBJ and as PLY reads back with the same counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mesh_repair.h"
#include "shadelab/mesh/mesh_writer.h"
#include "shadelab/mesh/obj_reader.h"
#include "shadelab/mesh/ply_reader.h"
#include "support/packaged_meshes.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using testing::packagedMeshFiles;

TEST(MeshRepairCorpus, EveryPackagedMeshRepairsWithNoCountWorseAndIdempotently) {
    std::vector<fs::path> files = packagedMeshFiles();
    if (files.empty()) GTEST_SKIP() << "neither assimp-testmodels nor openscad-testing-data";
    auto start = std::chrono::steady_clock::now();
    int checked = 0, rejected = 0;
    for (const fs::path& path : files) {
        SCOPED_TRACE(path.string());
        TriangleMesh mesh;
        try {
            mesh = loadMesh(path.string());
        } catch (const Error&) {
            ++rejected;  // the readers' refusals have their own tests (bad_input_test.cpp)
            continue;
        }
        ++checked;
        ProblemCounts input = countProblems(checkMesh(mesh));
        RepairReport report;
        TriangleMesh repaired = repairMesh(mesh, &report);
        ProblemCounts output = countProblems(checkMesh(repaired));
        EXPECT_EQ(describeWorsening(input, output), "")
            << "input: " << formatProblemCounts(input)
            << "\noutput: " << formatProblemCounts(output);
        EXPECT_EQ(report.after, output);

        RepairReport second;
        TriangleMesh again = repairMesh(repaired, &second);
        EXPECT_EQ(again.triangles, repaired.triangles) << formatRepairReport(second);
        EXPECT_TRUE(again.positions == repaired.positions);
        EXPECT_EQ(formatRepairReport(second).rfind("nothing to repair\n", 0), 0u)
            << formatRepairReport(second);

        std::string obj = formatObj(repaired), ply = formatPly(repaired);
        TriangleMesh fromObj = readObj(obj, "repaired.obj");
        TriangleMesh fromPly = readPly(std::string_view(ply), "repaired.ply");
        EXPECT_EQ(countProblems(checkMesh(fromObj)), output);
        EXPECT_EQ(countProblems(checkMesh(fromPly)), output);
        EXPECT_EQ(fromPly.triangles, repaired.triangles);
    }
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("repaired %d packaged meshes (%d files the readers refuse skipped) in %.1f s\n",
                checked, rejected, seconds);
    EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace shadelab
