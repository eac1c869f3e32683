"""Open3D 0.16's OffscreenRenderer (the Filament renderer meant for headless use): tried without
an X server. On Debian 12 it does not start; the harness records its message and exit status."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import open3d as o3d

import scene


def main(argv):
    args = scene.job_arguments(argv)
    mesh = o3d.io.read_triangle_mesh(scene.BUNNY)
    mesh.compute_vertex_normals()
    r = o3d.visualization.rendering.OffscreenRenderer(args.width, args.height)
    material = o3d.visualization.rendering.MaterialRecord()
    material.shader = "defaultLit"
    r.scene.add_geometry("bunny", mesh, material)
    r.setup_camera(scene.FOV_DEG, scene.TARGET, scene.EYE, scene.UP)
    o3d.io.write_image(args.out, r.render_to_image())


if __name__ == "__main__":
    main(sys.argv[1:])
