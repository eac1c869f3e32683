// The TOML scene file: reading one into a Scene, and writing a Scene back out so that reading
// the text again gives the same Scene. Every key is optional except object.mesh; a missing key
// keeps the Scene default (the same defaults as the command line). The keys of [output],
// [render], [camera], [[light]] and [object.material] and the top-level ambient are the rows of
// the parameter table (parameter_table.h; docs/cli.md lists them). A colour is [r, g, b] or one
// grey number, a vector [x, y, z], on|off true|false, a size [W, H] (or width and height).
// Beyond the table:
//
//   [output]
//   file = "out.png"               # relative to this file's folder; -o overrides it
//
//   [camera]                       # without eye or target the camera is framed on the objects;
//                                  # fov alone sets the framed camera's field of view, and up,
//                                  # near and far need eye or target
//
//   [[light]]                      # none: the renderer adds its default light; position is
//                                  # required for point and spot lights, direction for
//                                  # directional and spot lights
//
//   [[object]]                     # at least one
//   mesh = "bunny.obj"             # relative to this file's folder, or a primitive "sphere:32:64"
//   translate = [0, 0, 0]
//   rotate = [0, 90, 0]            # degrees about x, then y, then z; or [ax, ay, az, deg];
//                                  # or [[ax, ay, az, deg], ...] applied in the listed order
//   scale = 1                      # or [sx, sy, sz]; non-zero
//   # matrix = [[1,0,0,0], [0,1,0,0], [0,0,1,0], [0,0,0,1]]  # rows; instead of the three above
//   [object.material]              # the material rows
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
// (or translate and scale when it has no rotation). Mesh and output paths are written as stored,
// so they
// load the same meshes from a file in the working directory (or when absolute); see
// saveSceneFile for another folder. Light fields that the light's kind does not use are not
// written (they have no effect), and `fov` sets both scene.fovYDeg and the camera's.
std::string sceneToToml(const Scene& scene);

// Writes sceneToToml(scene) to path, first rewriting relative mesh and output paths (taken
// relative to the working directory) to be relative to path's folder, so that
// loadSceneFile(path) finds the same files and writes the same output. Throws Error(Output) when
// the file cannot be written.
void saveSceneFile(const Scene& scene, const std::string& path);

}  // namespace shadelab
