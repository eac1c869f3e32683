// The reference renderer of the Mesa tests: the same scene drawn by OpenGL (Mesa's llvmpipe,
// through an EGL context that needs no display), with the illumination model written a second
// time in GLSL. It shares only its inputs with Shadelab (the shading mesh, the resolved camera,
// the matrices), so a bug in Shadelab's rasterizer, clipper or shaders shows up as a difference.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// Renders scene as Shadelab's render() would; meshes[i] is the mesh of scene.objects[i].
// Honoured: every object, material and light kind, shading mode, interpolation, specular model,
// two-sided lighting, culling, term mask, background, ssaa and srgb. Not reproduced: the default
// light Shadelab adds to a scene without lights (such a scene is drawn with no light at all),
// and options.threads. Returns nullopt with the reason in *whyNot (when given) when no OpenGL
// context can be created or the draw fails. Not thread-safe: one process-wide context is made
// current on the calling thread.
std::optional<Image> renderWithOpenGL(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                                      std::string* whyNot);

// "GL_VERSION, GL_RENDERER" of the reference context ("" when it could not be started), so that
// a test log says which implementation the comparison was made against.
std::string openGLDescription();

}  // namespace shadelab
