// The TOML scene file: reading one into a Scene, and writing a Scene back out so that reading
// the text again gives the same Scene. Every key is optional except object.mesh; a missing key
// keeps the Scene default (the same defaults as the command line). The schema:
//
//   ambient = [1, 1, 1]            # I_a; a colour or intensity is [r, g, b] or one grey number
//
//   [output]
//   file = "out.png"               # relative to the working directory, as with -o
//   size = [800, 600]              # or width = 800, height = 600; 1..16384 per side
//   ssaa = 1                       # 1..16 samples per side of each pixel
//   srgb = false
//   background = [0, 0, 0]
//
//   [render]
//   shading = "phong"              # flat | gouraud | phong
//   interpolation = "perspective"  # perspective | screen
//   normals = "auto"               # auto | mean | area | angle
//   crease = 180.0                 # degrees, 0..180; 180 never splits
//   specular = "phong"             # phong | blinn
//   two_sided = true
//   cull = "none"                  # none | back | front
//   terms = ["ambient", "diffuse", "specular", "emission"]   # the terms that reach the image
//   threads = 0                    # 0 = all cores
//
//   [camera]                       # without eye or target the camera is framed on the objects
//   eye = [0, 0, 3]
//   target = [0, 0, 0]
//   up = [0, 1, 0]
//   fov = 45                       # vertical, degrees; alone it sets the framed camera's fov
//   near = 0.1                     # up, near and far need eye or target
//   far = 100
//
//   [[light]]                      # none: the renderer adds its default light
//   type = "point"                 # point | directional | spot
//   position = [2, 2, 2]           # required for point and spot lights
//   direction = [0, -1, 0]         # the way the light travels; directional and spot lights
//   intensity = 1                  # sets diffuse and specular; either given as well wins
//   diffuse = [1, 1, 1]            # I_d
//   specular = [1, 1, 1]           # I_s
//   attenuation = [1, 0, 0]        # a, b, c of 1 / (a + b d + c d^2); point and spot lights
//   cutoff = 30                    # spot half-angle, degrees, 0..90
//   exponent = 0                   # spot falloff exponent, >= 0
//
//   [[object]]                     # at least one
//   mesh = "bunny.obj"             # relative to this file's folder, or a primitive "sphere:32:64"
//   translate = [0, 0, 0]
//   rotate = [0, 90, 0]            # degrees about x, then y, then z; or [ax, ay, az, deg];
//                                  # or [[ax, ay, az, deg], ...] applied in the listed order
//   scale = 1                      # or [sx, sy, sz]; non-zero
//   # matrix = [[1,0,0,0], [0,1,0,0], [0,0,1,0], [0,0,0,1]]  # rows; instead of the three above
//   [object.material]
//   ka = 0.1
//   kd = 0.7
//   ks = 0.5
//   shininess = 32
//   color = [1, 1, 1]              # O_d
//   specular_color = [1, 1, 1]     # O_s
//   emission = [0, 0, 0]
//
// worldFromObject = translate * rotate * scale (scale first). A key that has no effect on a
// light's type (direction on a point light, cutoff on a directional one) is an error rather than
// silently ignored, and so is any key not listed above.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "shadelab/scene/scene.h"

namespace shadelab {

// Largest scene file read (a scene file holds a few dozen lines; this stops a mistaken
// `--scene huge.obj` from being read whole).
constexpr std::size_t kMaxSceneFileBytes = 16u << 20;

// Reads and parses the file at path (see parseSceneToml). Throws Error(Input) when the file
// cannot be read, Error(Limit) when it is larger than kMaxSceneFileBytes.
Scene loadSceneFile(const std::string& path);

// Parses scene-file text. pathForMessages names the file in errors, and its folder is where
// relative mesh paths are resolved ("scenes/a.toml" with mesh = "b.obj" gives "scenes/b.obj";
// a path with no folder leaves mesh paths as written). Starts from a default Scene; lights stay
// empty when the file lists none. Every problem throws Error(Input) with one line
// "PATH:LINE:COLUMN: message" naming the key (Error(Limit) for an image over kMaxImageSamples).
Scene parseSceneToml(std::string_view text, const std::string& pathForMessages);

// The scene as scene-file text that parseSceneToml reads back to the same values: every float
// is written in the shortest form that reads back exactly, the model transform as a matrix
// (or translate and scale when it has no rotation). Mesh paths are written as stored, so they
// load the same meshes from a file in the working directory (or when absolute); see
// saveSceneFile for another folder. Light fields that the light's kind does not use are not
// written (they have no effect), and `fov` sets both scene.fovYDeg and the camera's.
std::string sceneToToml(const Scene& scene);

// Writes sceneToToml(scene) to path, first rewriting relative mesh paths (taken relative to the
// working directory) to be relative to path's folder, so that loadSceneFile(path) finds the same
// files. Throws Error(Output) when the file cannot be written.
void saveSceneFile(const Scene& scene, const std::string& path);

}  // namespace shadelab
