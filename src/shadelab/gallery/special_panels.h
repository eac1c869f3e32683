// The panels of the gallery that are not renders of a command line: the Mach-band plot and its
// marks (figure 9), difference images (10), the T-junction zoom, wireframe and repaired mesh
// (11) and the vertex normals' error maps (12). The figures themselves are data files
// (scenes/gallery/*.sheet.toml, made into Figures by batch/gallery_figures.h); each of these
// functions completes the Figure built from its file, whose sections hold the renders the file
// asks for, in the file's order.
#pragma once

#include <string>

#include "shadelab/gallery/figure.h"
#include "shadelab/gallery/figures.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// Figure 9: one section of one render per row (flat, Gouraud). Each render gets red ticks at
// the ends of its middle row and, beside it, the plot of the real and perceived intensity
// along that row.
void addMachBandPlots(Figure& figure);

// Figure 10: one section of one row of two renders (screen, perspective). Adds the same row
// for facingScene (a file of the scenes folder) and, to each row, the difference of its two
// renders, times 4.
void addDifferencePanels(Figure& figure, const std::string& facingScene,
                         const GalleryOptions& options);

// Figure 11: one section of one render, of `before` (a mesh with T-junctions). Adds the zoom
// around the vertex at the origin and the edges with the T-junctions marked, then the same
// row for the mesh after repairMesh.
void addTJunctionRepair(Figure& figure, const Scene& before, const GalleryOptions& options);

// Figure 12: one section of two renders of base (a corrugated sheet, flat and averaged). Adds
// the sheet subdivided (corrugated_subdivided.obj beside base's mesh), a section of the cube of
// 12_cube.toml averaged and with crease 60, and a section of the irregular cap of 12_cap.toml
// (kCapRadius around kCapCentre) with normals mean, area and angle, its edges, each
// weighting's error against the true normal and the colour scale.
void addVertexNormalFixes(Figure& figure, const Scene& base, const GalleryOptions& options);

}  // namespace shadelab
