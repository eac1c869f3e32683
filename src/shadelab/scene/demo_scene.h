// The built-in demo scene that `shadelab render` draws when given neither a mesh nor a scene.
#pragma once

#include "shadelab/scene/scene.h"

namespace shadelab {

// A glossy red sphere, a gold torus and a small glowing sphere on a matte slab, lit by three
// coloured point lights with distance attenuation and seen through an explicit camera: every
// term of the illumination model (ambient, diffuse, coloured specular, emission, f_att) shows.
// Only primitive meshes, so it renders without any file.
Scene demoScene();

}  // namespace shadelab
