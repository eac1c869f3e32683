// `shadelab mesh check|repair`: the library's mesh_check / mesh_repair on a file or primitive.
#include "cli/mesh_command.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/mesh_contents.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mesh_repair.h"
#include "shadelab/mesh/mesh_writer.h"

namespace shadelab {
namespace {

constexpr const char* kMeshHelp =
    "usage: shadelab mesh check MESH [--tolerance R] [--list N] [--strict] [--allow-open]\n"
    "       shadelab mesh repair MESH -o OUT.obj|OUT.ply [--tolerance R]\n"
    "check prints counts, bounds, degenerate triangles, duplicate vertices, boundary and\n"
    "non-manifold edges, inconsistent winding and T-junctions (a vertex on an edge it is not\n"
    "part of) and duplicate triangles, each with positions. repair welds duplicates, removes\n"
    "degenerate triangles (folding slivers into a neighbour, collapsing the short edge of\n"
    "needles) and duplicate triangles, splits triangles at T-junctions and makes the winding\n"
    "consistent. Each step is kept only if check counts nothing more than before it; a step\n"
    "that would make a count worse is left out where it would, and the report says what it\n"
    "would add. Repairing the output again changes nothing.\n"
    "repair writes OBJ or PLY by the output's extension (atomically). It fills no holes.\n"
    "Boundary edges (holes) are a problem for a closed mesh, which check expects (but for the\n"
    "plane primitive). See docs/mesh-repair.md.\n"
    "  --tolerance R   distances below R times the bounding-box diagonal are zero [1e-5]\n"
    "  --list N        problems listed per kind                               [10]\n"
    "  --strict        check exits with 6 when it finds a problem\n"
    "  --allow-open    boundary edges are no problem: the mesh is an open surface\n";

}  // namespace

int runMeshCommand(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        std::cout << kMeshHelp;
        return args.empty() ? 2 : 0;
    }
    const std::string& action = args[0];
    if (action != "check" && action != "repair")
        throw Error(ErrorKind::Usage, "mesh: unknown action '" + action + "' (check or repair)");
    std::string input, output;
    MeshCheckOptions options;
    std::size_t listed = 10;
    bool strict = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw Error(ErrorKind::Usage, a + ": missing value");
            return args[++i];
        };
        auto number = [&](double lo, double hi) {
            const std::string& v = value();
            char* end = nullptr;
            double x = std::strtod(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !(x >= lo && x <= hi))
                throw Error(ErrorKind::Usage, a + ": expected a number in [" + std::to_string(lo) +
                                                  ", " + std::to_string(hi) + "], got '" + v + "'");
            return x;
        };
        if (a == "--help" || a == "-h") {
            std::cout << kMeshHelp;
            return 0;
        } else if (a == "-o" || a == "--output") {
            output = value();
        } else if (a == "--tolerance") {
            options.relativeTolerance = static_cast<float>(number(0, 0.1));
        } else if (a == "--list") {
            listed = static_cast<std::size_t>(number(0, 1e9));
        } else if (a == "--strict") {
            strict = true;
        } else if (a == "--allow-open") {
            options.allowOpen = true;
        } else if (!a.empty() && a[0] == '-') {
            throw Error(ErrorKind::Usage, "mesh " + action + ": unknown option '" + a + "'");
        } else if (input.empty()) {
            input = a;
        } else {
            throw Error(ErrorKind::Usage, "mesh " + action + ": more than one mesh given");
        }
    }
    if (input.empty()) throw Error(ErrorKind::Usage, "mesh " + action + ": no MESH given");
    TriangleMesh mesh = loadMesh(input);
    for (const std::string& warning : mesh.warnings) std::cerr << "warning: " << warning << "\n";
    // The plane primitive is an open surface by design; every other one is closed.
    if (isPrimitiveSpec(input) && input.substr(0, input.find(':')) == "plane")
        options.allowOpen = true;
    if (action == "check") {
        auto start = std::chrono::steady_clock::now();
        MeshReport report = checkMesh(mesh, options);
        double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        std::cout << input << "\n"
                  << formatMeshReport(report, mesh, listed) << formatMeshContents(mesh);
        std::fprintf(stderr, "checked in %.1f ms\n", ms);
        return strict && !report.clean() ? 6 : 0;
    }
    if (output.empty())
        throw Error(ErrorKind::Usage, "mesh repair: -o OUT.obj|OUT.ply is required");
    std::error_code ec;
    if (!isPrimitiveSpec(input) && std::filesystem::exists(output, ec) &&
        std::filesystem::equivalent(output, input, ec))
        throw Error(ErrorKind::Usage, output + ": refusing to write the repair over its input");
    RepairReport changes;
    TriangleMesh repaired = repairMesh(mesh, &changes, options);
    std::string text =
        formatMeshForPath(repaired, output, "repaired by shadelab mesh repair from " + input);
    writeOutputFile(output, text.data(), text.size());
    // The writers keep positions, triangles and file normals: say what the repaired file lacks
    // rather than let a coloured mesh turn white unnoticed.
    if (mesh.hasFileColors() || mesh.hasFileMaterials())
        std::cerr << "warning: " << output << ": the repaired mesh has none of " << input << "'s "
                  << (mesh.hasFileColors() ? "colours" : "materials")
                  << " (mesh repair writes positions, triangles and normals)\n";
    // With the mesh on standard output, the report goes to standard error.
    std::ostream& report = output == kStandardOutputPath ? std::cerr : std::cout;
    report << input << " -> " << output << "\n" << formatRepairReport(changes);
    report << "before repair: " << mesh.positions.size() << " vertices, " << mesh.triangles.size()
           << " triangles, " << formatProblemCounts(changes.before) << "\n";
    report << "after repair: " << repaired.positions.size() << " vertices, "
           << repaired.triangles.size() << " triangles, " << formatProblemCounts(changes.after)
           << "\n";
    return 0;
}

}  // namespace shadelab
