// The crease angle an object is drawn with. An STL file stores only facet normals: its author
// meant flat faces, and averaging them across a cube's edges renders a soft blob. So with
// `--normals auto` and no crease given, an STL mesh is split across edges sharper than
// kStlCreaseDeg (a cube stays a cube; a finely tessellated curved surface, whose neighbouring
// facets differ by less, stays smooth). Other files keep the lecture's averaging; `--crease 180`
// (or `--normals mean`, area, angle) gives an STL file pure averaging too.
#pragma once

#include "shadelab/scene/scene.h"

namespace shadelab {

constexpr float kStlCreaseDeg = 30.0f;

// options.creaseDeg, or kStlCreaseDeg for an STL file when no crease was given, as above.
float objectCreaseDeg(const SceneObject& object, const RenderOptions& options);

}  // namespace shadelab
