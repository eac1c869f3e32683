// Shadelab's public C++ API in one include, what an installed copy offers (docs/cpp-library.md):
// load a mesh or a scene file (or take the demo scene), render it with render() or a Renderer
// that keeps its buffers between frames, and write the image. Every failure is a shadelab::Error
// whose kind says what went wrong. The parameter table sets any option by its scene-file key or
// command-line flag, with the command line's value rules.
#pragma once

#include "shadelab/core/error.h"
#include "shadelab/image/image.h"
#include "shadelab/image/image_file.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/demo_scene.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene.h"
#include "shadelab/scene/scene_file.h"
