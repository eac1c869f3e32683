"""Open3D 0.16 (Debian's python3-open3d) the way that works on a CPU-only machine: a hidden
legacy Visualizer window under the harness's Xvfb (GLX on llvmpipe), the bunny read by
read_triangle_mesh with compute_vertex_normals, Open3D's own Phong lighting (its coefficients
are not settable), the same camera as a pinhole, and capture_screen_float_buffer written by
o3d.io.write_image. A frame = capture_screen_float_buffer(do_render=True): draw + read back."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
import open3d as o3d

import scene


def main(argv):
    args = scene.job_arguments(argv)
    w, h = args.width, args.height
    mesh = o3d.io.read_triangle_mesh(scene.BUNNY)
    mesh.compute_vertex_normals()
    vis = o3d.visualization.Visualizer()
    if not vis.create_window(width=w, height=h, visible=False):
        sys.exit("open3d: create_window failed (is DISPLAY an X server?)")
    vis.add_geometry(mesh)
    opt = vis.get_render_option()
    opt.background_color = np.array([0.0, 0.0, 0.0])
    opt.light_on = True
    opt.mesh_show_back_face = False
    # The scene's camera as a pinhole (OpenCV axes: x right, y down, z forward).
    right, up, forward = scene.camera_basis()
    extrinsic = np.identity(4)
    extrinsic[0, :3], extrinsic[1, :3], extrinsic[2, :3] = right, [-x for x in up], forward
    extrinsic[:3, 3] = -extrinsic[:3, :3] @ np.array(scene.EYE)
    focal = (h / 2) / np.tan(np.radians(scene.FOV_DEG) / 2)
    params = o3d.camera.PinholeCameraParameters()
    params.intrinsic = o3d.camera.PinholeCameraIntrinsic(w, h, focal, focal,
                                                         w / 2 - 0.5, h / 2 - 0.5)
    params.extrinsic = extrinsic
    vis.get_view_control().convert_from_pinhole_camera_parameters(params, allow_arbitrary=True)

    def draw():
        return vis.capture_screen_float_buffer(do_render=True)

    o3d.io.write_image(args.out, o3d.geometry.Image(
        (np.asarray(draw()) * 255 + 0.5).astype(np.uint8)))
    if args.frames:
        scene.print_frames(scene.frame_loop(draw, args.frames, args.warmup))
    vis.destroy_window()


if __name__ == "__main__":
    main(sys.argv[1:])
