"""moderngl on Mesa's llvmpipe: the bunny with a hand-written Phong shader of Shadelab's model
(I = k_a I_a O_d + k_d I_d (N.L) O_d + k_s I_s (R.V)^n O_s, per pixel), in a standalone
context (EGL, no X server, when moderngl can make one; else GLX under the harness's Xvfb), saved
as a PNG. A frame = clear + draw + read the pixels back into memory."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import moderngl
import numpy as np

import scene

VERTEX = """
#version 330
uniform mat4 view;
uniform mat4 proj;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_position;
out vec3 v_normal;
void main() {
    vec4 p = view * vec4(in_position, 1.0);
    v_position = p.xyz;
    v_normal = mat3(view) * in_normal;
    gl_Position = proj * p;
}
"""
FRAGMENT = """
#version 330
uniform vec3 light_eye;
uniform float ka, kd, ks, shininess, ambient;
in vec3 v_position;
in vec3 v_normal;
out vec4 colour;
void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(light_eye - v_position);
    vec3 v = normalize(-v_position);
    float nl = dot(n, l);
    vec3 i = vec3(ka * ambient);
    if (nl > 0.0) {
        vec3 r = reflect(-l, n);
        i += kd * nl + ks * pow(max(dot(r, v), 0.0), shininess);
    }
    colour = vec4(clamp(i, 0.0, 1.0), 1.0);
}
"""


def main(argv):
    args = scene.job_arguments(argv)
    w, h = args.width, args.height
    backend = os.environ.get("SHADELAB_BENCH_MODERNGL_BACKEND", "egl")
    ctx = moderngl.create_standalone_context(require=330,
                                             **({"backend": backend} if backend else {}))
    vertices, faces = scene.load_obj_numpy(scene.BUNNY)
    normals = scene.vertex_normals_numpy(vertices, faces)
    prog = ctx.program(vertex_shader=VERTEX, fragment_shader=FRAGMENT)
    view = scene.view_matrix()
    prog["view"].write(view.T.astype("f4").tobytes())
    prog["proj"].write(scene.projection_matrix(w, h).T.astype("f4").tobytes())
    prog["light_eye"].value = tuple((view @ np.array(scene.LIGHT + (1.0,)))[:3])
    for name, value in dict(ka=scene.KA, kd=scene.KD, ks=scene.KS, shininess=scene.SHININESS,
                            ambient=scene.AMBIENT).items():
        prog[name].value = value
    vbo = ctx.buffer(np.hstack([vertices, normals]).astype("f4").tobytes())
    ibo = ctx.buffer(faces.astype("u4").tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "3f 3f", "in_position", "in_normal")], ibo)
    fbo = ctx.simple_framebuffer((w, h))
    fbo.use()
    ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)

    def draw():
        fbo.clear(0.0, 0.0, 0.0, 1.0)
        vao.render(moderngl.TRIANGLES)
        return fbo.read(components=3)

    pixels = np.frombuffer(draw(), dtype=np.uint8).reshape(h, w, 3)[::-1]
    scene.write_png(args.out, np.ascontiguousarray(pixels).tobytes(), w, h)
    if args.frames:
        scene.print_frames(scene.frame_loop(draw, args.frames, args.warmup),
                           renderer=ctx.info["GL_RENDERER"], backend=backend or "default")


if __name__ == "__main__":
    main(sys.argv[1:])
