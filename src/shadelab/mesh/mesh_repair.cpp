// The step-checked rounds of mesh_repair.h; the steps themselves are in mesh_repair_steps.cpp.
#include "shadelab/mesh/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "shadelab/mesh/mesh_repair_steps.h"

namespace shadelab {
namespace {

struct NamedCount {
    std::size_t count;
    const char *one, *many;
    std::string text(std::size_t n) const {
        return std::to_string(n) + " " + (n == 1 ? one : many);
    }
};

// Each count with its names, in the order `mesh check` lists them.
std::array<NamedCount, 7> namedCounts(const ProblemCounts& c) {
    return {{{c.degenerateTriangles, "degenerate triangle", "degenerate triangles"},
             {c.duplicateVertices, "duplicate vertex", "duplicate vertices"},
             {c.boundaryEdges, "boundary edge", "boundary edges"},
             {c.nonManifoldEdges, "non-manifold edge", "non-manifold edges"},
             {c.inconsistentEdges, "inconsistent edge", "inconsistent edges"},
             {c.tJunctions, "T-junction", "T-junctions"},
             {c.duplicateTriangles, "duplicate triangle", "duplicate triangles"}}};
}

std::size_t totalOf(const ProblemCounts& c) {
    std::size_t total = 0;
    for (const NamedCount& n : namedCounts(c)) total += n.count;
    return total;
}

// One step's outcome on its copy of the mesh: whether it changed anything, and what.
struct StepResult {
    bool changed = false;
    std::string what;  // "welding 158 vertices": what a note says was skipped
};

std::string countOf(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The vertices of the problems of `after` (on `mesh`) that `before` (on `previous`, the same
// vertex numbering) did not have, for the kinds whose count grew.
std::vector<std::uint32_t> newProblemVertices(const MeshReport& before,
                                              const TriangleMesh& previous, const MeshReport& after,
                                              const TriangleMesh& mesh) {
    std::vector<std::uint32_t> out;
    auto edgesOf = [&](const std::vector<MeshEdge>& was, const std::vector<MeshEdge>& is) {
        if (is.size() <= was.size()) return;
        std::set<std::pair<std::uint32_t, std::uint32_t>> old;
        for (const MeshEdge& e : was) old.insert({e.a, e.b});
        for (const MeshEdge& e : is)
            if (!old.count({e.a, e.b})) out.insert(out.end(), {e.a, e.b});
    };
    edgesOf(before.boundaryEdges, after.boundaryEdges);
    edgesOf(before.nonManifoldEdges, after.nonManifoldEdges);
    edgesOf(before.inconsistentEdges, after.inconsistentEdges);
    if (after.tJunctions.size() > before.tJunctions.size()) {
        std::set<std::array<std::uint32_t, 3>> old;
        for (const TJunction& j : before.tJunctions) old.insert({j.vertex, j.a, j.b});
        for (const TJunction& j : after.tJunctions)
            if (!old.count({j.vertex, j.a, j.b})) out.insert(out.end(), {j.vertex, j.a, j.b});
    }
    if (after.degenerateTriangles.size() > before.degenerateTriangles.size()) {
        auto sortedCorners = [](Triangle t) {
            std::sort(t.begin(), t.end());
            return t;
        };
        std::set<Triangle> old;
        for (std::uint32_t t : before.degenerateTriangles)
            old.insert(sortedCorners(previous.triangles[t]));
        for (std::uint32_t t : after.degenerateTriangles)
            if (!old.count(sortedCorners(mesh.triangles[t])))
                out.insert(out.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
    }
    if (after.duplicateVertices.size() > before.duplicateVertices.size()) {
        std::set<std::pair<std::uint32_t, std::uint32_t>> old;
        for (const DuplicateVertex& d : before.duplicateVertices) old.insert({d.vertex, d.sameAs});
        for (const DuplicateVertex& d : after.duplicateVertices)
            if (!old.count({d.vertex, d.sameAs})) out.insert(out.end(), {d.vertex, d.sameAs});
    }
    if (after.duplicateTriangles.size() > before.duplicateTriangles.size()) {
        std::set<Triangle> old;
        for (const DuplicateTriangle& d : before.duplicateTriangles)
            old.insert(previous.triangles[d.triangle]);
        for (const DuplicateTriangle& d : after.duplicateTriangles)
            if (!old.count(mesh.triangles[d.triangle]))
                out.insert(out.end(), mesh.triangles[d.triangle].begin(),
                           mesh.triangles[d.triangle].end());
    }
    return out;
}

// The area of the triangles with finite corners, each set of corners once (report, of mesh,
// lists the repeats: they are the duplicate-triangle count's, not surface).
double surfaceArea(const TriangleMesh& mesh, const MeshReport& report) {
    auto areaOf = [&](const Triangle& t) {
        double a = 0.5 * static_cast<double>(length(faceNormalScaled(mesh, t)));
        return std::isfinite(a) ? a : 0.0;
    };
    double area = 0;
    for (const Triangle& t : mesh.triangles) area += areaOf(t);
    for (const DuplicateTriangle& d : report.duplicateTriangles)
        area -= areaOf(mesh.triangles[d.triangle]);
    return area;
}

// A step may lose this fraction of the surface area at most: welding, folding, collapsing and
// splitting move area by the tolerance only, so more means the tolerance is wrong for the mesh.
constexpr double kMaxAreaLoss = 0.01;

// Runs the step on a copy of mesh and keeps the copy if no count is worse and the step gains
// something (any count lower, or any flip, for orientation). When a count is worse, the vertices
// of the new problems are blocked and the step is tried again without them, a few times, so
// that a handful of bad places does not cost the whole step. Notes say what was not done.
template <typename Step, typename Keep>
bool runChecked(TriangleMesh& mesh, MeshReport& current, const MeshCheckOptions& options,
                const char* name, bool flipsCount, Step&& step, Keep&& keep,
                std::vector<std::string>& notes) {
    constexpr int kMaxAttempts = 32;
    std::vector<bool> blocked;
    std::string firstWorse, firstWhat;
    double areaBefore = -1;  // computed when first needed
    for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
        TriangleMesh candidate;
        candidate.positions = mesh.positions;
        candidate.triangles = mesh.triangles;
        StepResult result = step(candidate, current.tolerance, blocked);
        if (!result.changed) break;
        MeshReport after = checkMesh(candidate, options);
        ProblemCounts before = countProblems(current), now = countProblems(after);
        std::string worse = describeWorsening(before, now);
        if (areaBefore < 0) areaBefore = surfaceArea(mesh, current);
        double areaNow = surfaceArea(candidate, after);
        if (worse.empty() && areaNow < (1.0 - kMaxAreaLoss) * areaBefore) {
            // The tolerance is too coarse for this mesh (a stray vertex far away stretches the
            // bounds): the step would fold the surface away. No retry makes that better.
            char text[96];
            std::snprintf(text, sizeof text, "remove %.0f%% of the surface area",
                          100.0 * (1.0 - areaNow / areaBefore));
            notes.push_back(result.what + " skipped: it would " + text);
            return false;
        }
        if (worse.empty()) {
            if (!flipsCount && totalOf(now) >= totalOf(before)) {
                notes.push_back(result.what + " skipped: it would lower no count");
                return false;
            }
            if (!firstWorse.empty()) {
                std::size_t count =
                    static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), true));
                notes.push_back(std::string(name) + " left out at " +
                                countOf(count, "vertex", "vertices") + ": it would " + firstWorse);
            }
            keep();
            mesh = std::move(candidate);
            current = std::move(after);
            return true;
        }
        if (firstWorse.empty()) firstWorse = worse, firstWhat = result.what;
        bool grew = false;
        blocked.resize(mesh.positions.size(), false);
        for (std::uint32_t v : newProblemVertices(current, mesh, after, candidate))
            if (!blocked[v]) blocked[v] = grew = true;
        if (!grew) break;
    }
    if (!firstWorse.empty()) notes.push_back(firstWhat + " skipped: it would " + firstWorse);
    return false;
}

}  // namespace

ProblemCounts countProblems(const MeshReport& r) {
    return {r.degenerateTriangles.size(), r.duplicateVertices.size(), r.boundaryEdges.size(),
            r.nonManifoldEdges.size(),    r.inconsistentEdges.size(), r.tJunctions.size(),
            r.duplicateTriangles.size()};
}

std::string describeWorsening(const ProblemCounts& before, const ProblemCounts& after) {
    std::vector<std::string> parts;
    auto b = namedCounts(before), a = namedCounts(after);
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].count > b[i].count) parts.push_back(a[i].text(a[i].count - b[i].count));
    std::string out = parts.empty() ? "" : "add ";
    for (std::size_t i = 0; i < parts.size(); ++i)
        out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
    return out;
}

std::string formatProblemCounts(const ProblemCounts& counts) {
    std::string out;
    for (const NamedCount& n : namedCounts(counts))
        out += (out.empty() ? "" : ", ") + n.text(n.count);
    return out;
}

TriangleMesh repairMesh(const TriangleMesh& input, RepairReport* reportOut,
                        const MeshCheckOptions& options) {
    RepairReport report;
    TriangleMesh mesh;
    mesh.positions = input.positions;
    mesh.triangles = input.triangles;
    report.droppedFileNormals = input.hasFileNormals();
    MeshReport current = checkMesh(mesh, options);
    report.before = countProblems(current);
    // Every kept step lowers the sum of the counts or, for orientation, makes a piece face
    // outward (which stays so), so the rounds end; the bound is a guard only.
    constexpr int kMaxRounds = 64;
    for (int round = 0; round < kMaxRounds; ++round) {
        std::vector<std::string> notes;
        bool changed = false;
        std::size_t welded = 0;
        changed |= runChecked(
            mesh, current, options, "welding", false,
            [&](TriangleMesh& m, float tolerance, const std::vector<bool>& blocked) {
                welded = detail::weldVertices(m, tolerance, blocked);
                return StepResult{welded > 0, "welding " + countOf(welded, "vertex", "vertices")};
            },
            [&] { report.weldedVertices += welded; }, notes);
        detail::DegenerateRemoval removal;
        changed |= runChecked(
            mesh, current, options, "removing degenerate triangles", false,
            [&](TriangleMesh& m, float tolerance, const std::vector<bool>& blocked) {
                removal = detail::removeDegenerateTriangles(m, tolerance, blocked);
                return StepResult{
                    removal.removed() > 0,
                    "removing " +
                        countOf(removal.removed(), "degenerate triangle", "degenerate triangles"),
                };
            },
            [] {}, notes);
        detail::NeedleCollapse needles;
        changed |= runChecked(
            mesh, current, options, "collapsing short edges", false,
            [&](TriangleMesh& m, float tolerance, const std::vector<bool>& blocked) {
                needles = detail::collapseNeedles(m, tolerance, blocked);
                return StepResult{
                    needles.edges > 0,
                    "collapsing " + countOf(needles.edges, "short edge", "short edges")};
            },
            [&] { report.collapsedEdges += needles.edges; }, notes);
        std::size_t duplicates = 0;
        changed |= runChecked(
            mesh, current, options, "removing duplicate triangles", false,
            [&](TriangleMesh& m, float, const std::vector<bool>& blocked) {
                duplicates = detail::removeDuplicateTriangles(m, blocked);
                return StepResult{
                    duplicates > 0,
                    "removing " + countOf(duplicates, "duplicate triangle", "duplicate triangles")};
            },
            [&] { report.removedDuplicates += duplicates; }, notes);
        detail::TJunctionSplit split;
        changed |= runChecked(
            mesh, current, options, "splitting at T-junctions", false,
            [&](TriangleMesh& m, float tolerance, const std::vector<bool>& blocked) {
                split = detail::splitTJunctions(m, tolerance, current.tJunctions, blocked);
                return StepResult{
                    split.junctions > 0,
                    "splitting at " + countOf(split.junctions, "T-junction", "T-junctions")};
            },
            [&] {
                report.tJunctionsSplit += split.junctions;
                report.splitTriangles += split.triangles;
                report.addedTriangles += split.added;
            },
            notes);
        std::size_t flipped = 0;
        changed |= runChecked(
            mesh, current, options, "orienting", true,
            [&](TriangleMesh& m, float, const std::vector<bool>&) {
                flipped = detail::orientPieces(m);
                return StepResult{flipped > 0,
                                  "flipping " + countOf(flipped, "triangle", "triangles")};
            },
            [&] { report.flippedTriangles += flipped; }, notes);
        // The notes of the round that changed nothing describe the result.
        report.notes = std::move(notes);
        if (!changed) break;
    }
    // Welded and collapsed vertices are unreferenced now too; they are counted as such.
    report.removedUnreferenced =
        detail::compactVertices(mesh) - report.weldedVertices - report.collapsedEdges;
    report.after = countProblems(current);
    // What no step could do without making a degenerate triangle or a count worse (the notes
    // above name the counts where a step was left out for that).
    if (report.after.degenerateTriangles > 0)
        report.notes.push_back(
            "degenerate triangles left: " + std::to_string(report.after.degenerateTriangles) +
            " (no fold or collapse removes them without harm)");
    if (report.after.tJunctions > 0)
        report.notes.push_back(
            "T-junctions left: " + std::to_string(report.after.tJunctions) +
            " (a split there would make a degenerate triangle or a count worse)");
    // No kept step adds one, so this is how many of the input's are gone.
    report.removedDegenerate = report.before.degenerateTriangles - report.after.degenerateTriangles;
    if (reportOut) *reportOut = std::move(report);
    return mesh;
}

std::string formatRepairReport(const RepairReport& r) {
    std::string out;
    char line[160];
    auto add = [&](std::size_t count, const char* what) {
        if (count == 0) return;
        std::snprintf(line, sizeof line, "%s %zu\n", what, count);
        out += line;
    };
    add(r.weldedVertices, "welded duplicate vertices:");
    add(r.removedDegenerate, "removed degenerate triangles:");
    add(r.collapsedEdges, "short edges of needles collapsed:");
    add(r.removedDuplicates, "removed duplicate triangles:");
    add(r.tJunctionsSplit, "split T-junctions:");
    add(r.splitTriangles, "triangles split at T-junctions:");
    add(r.addedTriangles, "triangles added by the splits:");
    add(r.flippedTriangles, "triangles flipped to a consistent winding:");
    add(r.removedUnreferenced, "unreferenced vertices removed:");
    if (r.droppedFileNormals) out += "file normals dropped (renderers recompute them)\n";
    if (out.empty()) out = "nothing to repair\n";
    for (const std::string& note : r.notes) out += note + "\n";
    return out;
}

}  // namespace shadelab
