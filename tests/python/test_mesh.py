"""shadelab.Mesh from NumPy arrays and shadelab.load_mesh: the readers' rules and limits, every
dtype and layout, hostile input refused with a message, and read-only views without copies."""

import gc
import os
import pathlib
import resource
import sys
import threading
import time

import numpy as np
import pytest
from numpy.lib.stride_tricks import as_strided

import shadelab

# A tetrahedron: integer coordinates, exact in every dtype.
VERTICES = np.array([[0, 0, 0], [2, 0, 0], [0, 3, 0], [0, 0, 1]], dtype=np.float64)
FACES = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]], dtype=np.int64)
NORMALS = np.array([[-1, -1, -1], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float32)
COLORS = np.array([[0, 0.25, 0.5], [1, 0, 0], [0, 1, 0], [0.75, 0.75, 0.75]], dtype=np.float32)

FLOAT_TYPES = [np.float32, np.float64]
INT_TYPES = [np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32, np.uint64]


def write_obj(path, vertices, faces, normals=None, colors=None):
    """An OBJ with the arrays' values, written with enough digits to read back exactly."""
    lines = []
    for i, v in enumerate(np.asarray(vertices, dtype=np.float32)):
        extra = "" if colors is None else " " + " ".join(repr(float(c)) for c in colors[i])
        lines.append("v " + " ".join(repr(float(x)) for x in v) + extra)
    if normals is not None:
        for n in np.asarray(normals, dtype=np.float32):
            lines.append("vn " + " ".join(repr(float(x)) for x in n))
    for f in faces:
        corners = [str(int(i) + 1) for i in f]
        if normals is not None:
            corners = [c + "//" + c for c in corners]
        lines.append("f " + " ".join(corners))
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def test_a_mesh_from_arrays_has_the_arrays_of_a_mesh_read_from_an_obj_with_them(tmp_path):
    rng = np.random.default_rng(7)
    vertices = (VERTICES * 0.37 + rng.random((4, 3))).astype(np.float32)
    normals = (NORMALS + rng.random((4, 3)) * 0.1).astype(np.float32)
    colors = rng.random((4, 3)).astype(np.float32)
    path = tmp_path / "tetra.obj"
    write_obj(path, vertices, FACES, normals, colors)
    from_file = shadelab.load_mesh(path)
    from_arrays = shadelab.Mesh(vertices, FACES, normals=normals, colors=colors)
    for name in ("vertices", "faces", "normals", "colors"):
        assert np.array_equal(getattr(from_arrays, name), getattr(from_file, name)), name
    assert from_arrays.vertices.dtype == np.float32
    assert from_arrays.faces.dtype == np.uint32
    assert np.array_equal(from_arrays.vertices, vertices)
    assert np.array_equal(from_arrays.faces, FACES)


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_a_mesh_from_arrays_renders_the_bytes_of_the_same_mesh_from_an_obj_file(tmp_path,
                                                                                shading):
    rng = np.random.default_rng(11)
    vertices = (VERTICES * 0.5 + rng.random((4, 3)) * 0.2).astype(np.float32)
    normals = (NORMALS + rng.random((4, 3)) * 0.3).astype(np.float32)
    colors = rng.random((4, 3)).astype(np.float32)
    path = tmp_path / "tetra.obj"
    write_obj(path, vertices, FACES, normals, colors)
    options = dict(size=(96, 64), shading=shading, eye=(-2, -1.5, -2.5))  # sees three faces
    from_arrays = shadelab.render(shadelab.Mesh(vertices, FACES, normals, colors), **options)
    from_file = shadelab.render(str(path), **options)
    assert from_arrays.shape == (64, 96, 3)
    assert np.array_equal(from_arrays, from_file)
    # Not a blank frame: the mesh covers pixels in more than one shade.
    assert len(np.unique(from_arrays.reshape(-1, 3), axis=0)) > 3
    # And the arrays' normals and colours are the ones drawn: without them the image differs.
    assert not np.array_equal(shadelab.render(shadelab.Mesh(vertices, FACES), **options),
                              from_arrays)


def test_load_mesh_gives_the_values_of_the_file(tmp_path):
    path = tmp_path / "quad.obj"
    path.write_text("v 0.1 0.2 0.3\nv 1.5 0 0\nv 1 1 -2.25\nv 0 1 0\nf 1 2 3 4\n")
    mesh = shadelab.load_mesh(str(path))
    assert mesh.vertices.tolist() == np.array(
        [[0.1, 0.2, 0.3], [1.5, 0, 0], [1, 1, -2.25], [0, 1, 0]], dtype=np.float32).tolist()
    assert mesh.faces.shape == (2, 3)
    assert mesh.normals is None and mesh.colors is None
    assert len(mesh) == 2


def test_load_mesh_takes_path_like_objects_and_primitive_specs(tmp_path):
    path = tmp_path / "t.obj"
    write_obj(path, VERTICES, FACES)
    assert np.array_equal(shadelab.load_mesh(path).vertices, VERTICES)
    assert np.array_equal(shadelab.load_mesh(os.fsencode(path)).vertices, VERTICES)
    sphere = shadelab.load_mesh("sphere:8:16")
    assert len(sphere) == 2 * 16 * (8 - 1)
    assert sphere.source == "sphere:8:16"
    assert repr(sphere) == "<shadelab.Mesh 114 vertices, 224 triangles from 'sphere:8:16'>"


def test_a_path_that_is_not_utf8_reads_back_as_os_fsdecode_spells_it(tmp_path):
    path = os.fsencode(tmp_path) + b"/caf\xe9.obj"
    write_obj(os.fsdecode(path), VERTICES, FACES)
    mesh = shadelab.load_mesh(path)
    assert mesh.source == os.fsdecode(path)
    assert os.fsencode(mesh.source) == path
    assert np.array_equal(mesh.vertices, VERTICES)


def test_load_mesh_reports_the_file_as_an_input_error(tmp_path):
    path = tmp_path / "bad.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(shadelab.InputError, match=r"bad\.obj:4: vertex index 9 is out of range"):
        shadelab.load_mesh(path)
    with pytest.raises(shadelab.InputError, match="cannot open"):
        shadelab.load_mesh(tmp_path / "missing.obj")
    with pytest.raises(TypeError):
        shadelab.load_mesh(42)


@pytest.mark.parametrize("dtype", FLOAT_TYPES + INT_TYPES)
def test_vertices_and_normals_of_every_numeric_dtype_give_the_same_mesh(dtype):
    mesh = shadelab.Mesh(VERTICES.astype(dtype), FACES, normals=VERTICES.astype(dtype))
    assert np.array_equal(mesh.vertices, VERTICES)
    assert np.array_equal(mesh.normals, VERTICES)


@pytest.mark.parametrize("dtype", INT_TYPES)
def test_faces_of_every_integer_dtype_give_the_same_mesh(dtype):
    assert np.array_equal(shadelab.Mesh(VERTICES, FACES.astype(dtype)).faces, FACES)


def test_fortran_order_strided_negative_stride_and_swapped_byte_views_give_the_same_mesh():
    vertices = VERTICES + np.arange(12).reshape(4, 3) * 0.1
    expected = shadelab.Mesh(vertices, FACES)
    views = {
        "fortran": (np.asfortranarray(vertices), np.asfortranarray(FACES)),
        "every other row": (np.repeat(vertices, 2, axis=0)[::2], np.repeat(FACES, 2, axis=0)[::2]),
        "reversed rows": (vertices[::-1].copy()[::-1], FACES[::-1].copy()[::-1]),
        "reversed columns": (vertices[:, ::-1].copy()[:, ::-1], FACES[:, ::-1].copy()[:, ::-1]),
        "big endian": (vertices.astype(">f8"), FACES.astype(">i4")),
        "read-only": (vertices.copy(), FACES.copy()),
    }
    for array in views["read-only"]:
        array.setflags(write=False)
    for name, (v, f) in views.items():
        mesh = shadelab.Mesh(v, f)
        assert np.array_equal(mesh.vertices, expected.vertices), name
        assert np.array_equal(mesh.faces, expected.faces), name


def test_nested_lists_are_taken_as_numpy_would_read_them():
    mesh = shadelab.Mesh(VERTICES.tolist(), FACES.tolist(), normals=NORMALS.tolist(),
                         colors=[[255, 0, 0]] * 4)
    assert np.array_equal(mesh.vertices, VERTICES)
    assert np.array_equal(mesh.faces, FACES)
    assert np.array_equal(mesh.colors, np.tile(np.float32([1, 0, 0]), (4, 1)))


def test_other_array_likes_are_read_through_numpy():
    masked = np.ma.masked_array(VERTICES, mask=np.zeros_like(VERTICES, dtype=bool))
    for vertices in (masked, memoryview(VERTICES.astype(np.float32)),
                     tuple(map(tuple, VERTICES))):
        assert np.array_equal(shadelab.Mesh(vertices, FACES).vertices, VERTICES)


def test_the_mesh_keeps_its_own_copy_of_the_values():
    vertices, faces = VERTICES.copy(), FACES.copy()
    mesh = shadelab.Mesh(vertices, faces)
    vertices[:] = 7
    faces[:] = 0
    assert np.array_equal(mesh.vertices, VERTICES)
    assert np.array_equal(mesh.faces, FACES)


def test_uint8_colours_are_0_to_255_and_float_colours_0_to_1():
    as_bytes = shadelab.Mesh(VERTICES, FACES, colors=np.uint8([[0, 51, 255]] * 4))
    assert np.array_equal(as_bytes.colors, np.float32([[0, 51, 255]] * 4) * np.float32(1 / 255))
    as_floats = shadelab.Mesh(VERTICES, FACES, colors=COLORS)
    assert np.array_equal(as_floats.colors, COLORS)


@pytest.mark.parametrize("array, shape", [
    (np.float32(1), "()"),
    (np.zeros(4), "(4,)"),
    (np.zeros((4, 2)), "(4, 2)"),
    (np.zeros((4, 4)), "(4, 4)"),
    (np.zeros((2, 2, 3)), "(2, 2, 3)"),
])
def test_arrays_of_the_wrong_shape_are_refused(array, shape):
    with pytest.raises(shadelab.UsageError) as error:
        shadelab.Mesh(array, FACES)
    assert str(error.value) == f"vertices: expected an array of shape (V, 3), got shape {shape}"
    with pytest.raises(shadelab.UsageError, match=r"^faces: expected an array of shape \(F, 3\)"):
        shadelab.Mesh(VERTICES, np.zeros((4, 4), dtype=np.int32))
    with pytest.raises(shadelab.UsageError, match=r"^normals: expected an array of shape \(4, 3\)"):
        shadelab.Mesh(VERTICES, FACES, normals=NORMALS[:3])


@pytest.mark.parametrize("array, name", [
    (np.ones((4, 3), dtype=bool), "bool"),
    (np.ones((4, 3), dtype=np.complex128), "complex128"),
    (np.ones((4, 3), dtype=object), "object"),
    (np.full((4, 3), "1"), "<U1"),
    (np.ones((4, 3), dtype=np.float16), "float16"),
    (np.ones((4, 3), dtype=np.dtype([("x", "<f4")])), "[('x', '<f4')]"),
])
def test_dtypes_without_a_meaning_here_are_refused(array, name):
    with pytest.raises(shadelab.UsageError) as error:
        shadelab.Mesh(array, FACES)
    assert str(error.value) == f"vertices: expected a float or integer array, got {name}"
    with pytest.raises(shadelab.UsageError) as error:
        shadelab.Mesh(VERTICES, array)
    assert str(error.value) == f"faces: expected an integer array, got {name}"


def test_float_faces_are_refused_rather_than_cast():
    with pytest.raises(shadelab.UsageError,
                       match="^faces: expected an integer array, got float64$"):
        shadelab.Mesh(VERTICES, FACES.astype(np.float64))


def test_inputs_numpy_cannot_make_a_numeric_array_of_are_refused():
    with pytest.raises(shadelab.UsageError, match="^vertices: "):
        shadelab.Mesh([[0, 0, 0], [1, 0]], FACES)  # ragged
    with pytest.raises(shadelab.UsageError, match=r"^vertices: expected .* got shape \(\)"):
        shadelab.Mesh(None, FACES)
    with pytest.raises(shadelab.UsageError, match=r"^vertices: expected .* got shape \(\)"):
        shadelab.Mesh("0 0 0", FACES)
    with pytest.raises(shadelab.UsageError, match="^vertices: .*object"):
        shadelab.Mesh([[0, 0, None]] * 4, FACES)


@pytest.mark.parametrize("value, text", [(np.nan, "nan"), (np.inf, "inf"), (-np.inf, "-inf")])
def test_non_finite_values_are_refused_naming_the_row(value, text):
    vertices = VERTICES.copy()
    vertices[3, 1] = value
    with pytest.raises(shadelab.InputError) as error:
        shadelab.Mesh(vertices, FACES)
    assert str(error.value) == f"vertices[3]: coordinate 1 is not finite ({text})"
    normals = NORMALS.copy()
    normals[2, 0] = value
    with pytest.raises(shadelab.InputError) as error:
        shadelab.Mesh(VERTICES, FACES, normals=normals)
    assert str(error.value) == f"normals[2]: component 0 is not finite ({text})"
    colors = COLORS.copy()
    colors[1, 2] = value
    with pytest.raises(shadelab.InputError) as error:
        shadelab.Mesh(VERTICES, FACES, colors=colors)
    assert str(error.value) == f"colors[1]: channel 2 is not finite ({text})"


def test_values_beyond_float32_and_colours_beyond_their_range_are_refused():
    with pytest.raises(shadelab.InputError,
                       match=r"^vertices\[0\]: coordinate 2 \(1e\+300\) is beyond the float32"):
        shadelab.Mesh(np.float64([[0, 0, 1e300]] * 4), FACES)
    with pytest.raises(shadelab.InputError, match=r"^colors\[0\]: channel 0 is 255, outside 0..1"):
        shadelab.Mesh(VERTICES, FACES, colors=np.float32([[255, 0, 0]] * 4))
    with pytest.raises(shadelab.InputError,
                       match=r"^colors\[0\]: channel 0 is 300, outside 0..255"):
        shadelab.Mesh(VERTICES, FACES, colors=[[300, 0, 0]] * 4)


@pytest.mark.parametrize("index, text", [
    (np.int64(-1), "-1"), (np.int64(4), "4"), (np.uint64(2**32), "4294967296"),
    (np.uint64(2**64 - 1), "18446744073709551615"), (np.int8(-128), "-128"),
])
def test_indices_out_of_range_are_refused_never_wrapped(index, text):
    faces = FACES.astype(np.asarray(index).dtype)
    faces[2, 1] = index
    with pytest.raises(shadelab.InputError) as error:
        shadelab.Mesh(VERTICES, faces)
    assert str(error.value) == f"faces[2]: index {text} is out of range (4 vertices)"


def test_no_faces_is_refused_as_a_file_without_faces_is():
    with pytest.raises(shadelab.InputError, match="^faces: no triangles$"):
        shadelab.Mesh(VERTICES, np.zeros((0, 3), dtype=np.int32))


def test_a_broadcast_view_claiming_a_billion_rows_is_refused_by_the_limit_without_allocating():
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    huge = as_strided(np.zeros(3, dtype=np.float32), shape=(10**9, 3), strides=(0, 4))
    with pytest.raises(shadelab.LimitError) as error:
        shadelab.Mesh(huge, FACES)
    assert str(error.value) == "vertices: 1000000000 vertices (the limit is 50000000)"
    huge_faces = as_strided(np.zeros(3, dtype=np.int64), shape=(10**9, 3), strides=(0, 8))
    with pytest.raises(shadelab.LimitError) as error:
        shadelab.Mesh(VERTICES, huge_faces)
    assert str(error.value) == "faces: 1000000000 triangles (the limit is 50000000)"
    grown_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before
    assert grown_kib < 100_000


def test_error_classes_are_the_documented_ones():
    assert issubclass(shadelab.UsageError, ValueError)
    assert issubclass(shadelab.UsageError, shadelab.Error)
    assert issubclass(shadelab.InputError, shadelab.Error)
    assert issubclass(shadelab.LimitError, shadelab.Error)


def test_views_are_read_only_share_the_meshs_memory_and_keep_it_alive():
    mesh = shadelab.Mesh(VERTICES, FACES, normals=NORMALS, colors=COLORS)
    for name in ("vertices", "faces", "normals", "colors"):
        first, second = getattr(mesh, name), getattr(mesh, name)
        assert np.shares_memory(first, second), name
        assert not first.flags.writeable, name
        with pytest.raises(ValueError):
            first[0, 0] = 1
        with pytest.raises(ValueError):
            first.setflags(write=True)
    # The input arrays were copied into the mesh, not referenced.
    assert not np.shares_memory(mesh.vertices, VERTICES)
    vertices = shadelab.Mesh(VERTICES, FACES).vertices
    gc.collect()
    assert np.array_equal(vertices, VERTICES)


def test_len_repr_and_bounds():
    mesh = shadelab.Mesh(VERTICES, FACES, normals=NORMALS)
    assert len(mesh) == 4
    assert repr(mesh) == "<shadelab.Mesh 4 vertices, 4 triangles, normals>"
    assert np.array_equal(mesh.bounds, np.float32([[0, 0, 0], [2, 3, 1]]))
    one = shadelab.Mesh(VERTICES[:3], FACES[:1], colors=COLORS[:3])
    assert repr(one) == "<shadelab.Mesh 3 vertices, 1 triangle, colors>"
    assert mesh.source == "" and mesh.warnings == ()


def test_per_vertex_normals_and_colours_index_like_the_faces():
    mesh = shadelab.Mesh(VERTICES, FACES, normals=NORMALS, colors=COLORS)
    assert np.array_equal(mesh.normal_faces, FACES)
    assert np.array_equal(mesh.color_faces, FACES)
    bare = shadelab.Mesh(VERTICES, FACES)
    assert bare.normals is None and bare.normal_faces is None
    assert bare.colors is None and bare.color_faces is None


def test_a_file_whose_normals_have_their_own_indices_gives_them_with_normal_faces(tmp_path):
    path = tmp_path / "flat.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 4//1 3//1\n")
    mesh = shadelab.load_mesh(path)
    assert mesh.normals.tolist() == [[0, 0, 1]]
    assert mesh.normal_faces.tolist() == [[0, 0, 0], [0, 0, 0]]
    assert mesh.faces.shape == (2, 3)


def ticks_of_another_thread_during(call):
    """How often another Python thread ran while call() ran. With a switch interval longer than
    the test, this thread never hands the GIL over on its own: the other thread can only run
    while the call has released it."""
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.0001)  # releases the GIL between ticks

    interval = sys.getswitchinterval()
    sys.setswitchinterval(30)
    thread = threading.Thread(target=count)
    try:
        thread.start()
        before = ticks
        call()
        return ticks - before
    finally:
        done.set()
        thread.join()
        sys.setswitchinterval(interval)


def test_other_threads_run_while_a_large_mesh_is_built():
    n = 3_000_000
    vertices = np.random.default_rng(1).random((n, 3))
    faces = np.random.default_rng(2).integers(0, n, size=(n, 3))
    assert ticks_of_another_thread_during(lambda: shadelab.Mesh(vertices, faces)) > 0


def test_other_threads_run_while_a_mesh_is_loaded():
    assert ticks_of_another_thread_during(lambda: shadelab.load_mesh("sphere:2000:4000")) > 0
