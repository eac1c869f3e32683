"""The GIL is released while rendering and loading, and threads never corrupt a frame.

A Python thread that counts and notes the time every thousand counts shows whether it ran while
the main thread was inside a render: with the GIL held it could not run at all between the call's
start and end, so its notes would leave a gap as long as the render.
"""

import threading
import time

import numpy as np
import pytest

import shadelab
from conftest import BUNNY, MESHES, write_grid_stl


class Counter:
    """A thread counting as fast as Python can, noting the time every 1,000 counts."""

    def __init__(self):
        self.count = 0
        self.stamps = []
        self._stop = False
        self._started = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        self._started.set()
        while not self._stop:
            self.count += 1
            if self.count % 1000 == 0:
                self.stamps.append(time.monotonic())

    def __enter__(self):
        self._thread.start()
        self._started.wait()
        time.sleep(0.01)
        return self

    def __exit__(self, *exc):
        self._stop = True
        self._thread.join()

    def progress_during(self, start, end):
        """(counts noted between start and end, longest stretch without a note there, seconds)."""
        inside = [t for t in self.stamps if start <= t <= end]
        edges = [start, *inside, end]
        return 1000 * len(inside), max(b - a for a, b in zip(edges, edges[1:]))


def timed(call):
    start = time.monotonic()
    result = call()
    return result, start, time.monotonic()


def test_another_thread_counts_during_a_long_render():
    renderer = shadelab.Renderer()
    mesh = shadelab.load_mesh(str(BUNNY))
    # One render thread, so that the counter has the other core.
    options = dict(size=(1920, 1080), ssaa=3, threads=1)
    with Counter() as counter:
        image, start, end = timed(lambda: renderer.render(mesh, **options))
    assert image.shape == (1080, 1920, 3)
    counts, longest_gap = counter.progress_during(start, end)
    took = end - start
    assert took > 0.1, "the render is too short to tell"
    # Held, the GIL would leave one gap as long as the render.
    assert counts > 10_000, (counts, took)
    assert longest_gap < 0.5 * took, (longest_gap, took)


def test_another_thread_counts_during_the_module_level_render():
    with Counter() as counter:
        _, start, end = timed(lambda: shadelab.render(str(BUNNY), size=(1920, 1080), ssaa=2,
                                                      threads=1))
    counts, longest_gap = counter.progress_during(start, end)
    assert counts > 10_000 and longest_gap < 0.5 * (end - start), (counts, longest_gap)


def test_another_thread_counts_while_a_mesh_loads(tmp_path):
    path = tmp_path / "grid.stl"
    write_grid_stl(path, 400)  # 320,000 triangles: a read long enough to tell
    # The best of three reads, so that a busy machine's scheduling does not decide: with the GIL
    # held every read would leave one gap as long as itself.
    ratios = []
    for _ in range(3):
        with Counter() as counter:
            mesh, start, end = timed(lambda: shadelab.load_mesh(str(path)))
        assert len(mesh) == 320_000
        counts, longest_gap = counter.progress_during(start, end)
        ratios.append((longest_gap / (end - start), counts, end - start))
    assert min(ratios)[0] < 0.5, ratios


# Different parameters per thread, so that a mix-up of state between calls shows in the pixels.
JOBS = [
    dict(size=(96, 72), shading="flat", shininess=4, color=(1, 0.2, 0.2)),
    dict(size=(80, 60), shading="phong", shininess=90, specular="blinn", ks=0.9),
    dict(size=(96, 72), shading="gouraud", two_sided=True, azimuth=60, ssaa=2),
    dict(size=(64, 64), shading="phong", light={"position": (0, 3, 1), "diffuse": (0, 0, 1)},
         terms=["diffuse", "specular"]),
]


def lone(mesh, options):
    return np.array(shadelab.render(mesh, **options))


def run_threads(target, n):
    errors = []

    def guarded(i):
        try:
            target(i)
        except BaseException as e:  # noqa: BLE001 - reported in the main thread
            errors.append(e)

    # Daemon threads with a deadline: a deadlock fails the test instead of hanging the suite.
    threads = [threading.Thread(target=guarded, args=(i,), daemon=True) for i in range(n)]
    for t in threads:
        t.start()
    deadline = time.monotonic() + 120
    for t in threads:
        t.join(max(0.0, deadline - time.monotonic()))
    assert not any(t.is_alive() for t in threads), "threads still running after 120 s: deadlock?"
    if errors:
        raise errors[0]


@pytest.mark.parametrize("mesh", [MESHES[0], str(BUNNY)])
def test_two_threads_sharing_one_renderer_get_the_lone_images(mesh):
    expected = [lone(mesh, JOBS[i]) for i in range(2)]
    renderer = shadelab.Renderer()
    results = {0: [], 1: []}

    def work(i):
        for _ in range(15):
            results[i].append(np.array(renderer.render(mesh, **JOBS[i])))

    run_threads(work, 2)
    for i in range(2):
        for got in results[i]:
            np.testing.assert_array_equal(got, expected[i])


def test_many_threads_with_their_own_renderers_get_the_lone_images():
    meshes = [MESHES[i % len(MESHES)] for i in range(len(JOBS))]
    expected = [lone(meshes[i], JOBS[i]) for i in range(len(JOBS))]
    results = [[] for _ in JOBS]

    def work(i):
        renderer = shadelab.Renderer()
        for _ in range(8):
            results[i].append(np.array(renderer.render(meshes[i], **JOBS[i])))

    run_threads(work, len(JOBS))
    for i, images in enumerate(results):
        assert len(images) == 8
        for got in images:
            np.testing.assert_array_equal(got, expected[i])


def test_images_kept_across_threads_stay_as_rendered():
    # The Renderer's pool must not hand out a buffer that a live image still uses.
    renderer = shadelab.Renderer()
    kept = []

    def work(i):
        for _ in range(6):
            kept.append((i, renderer.render("torus:1:0.3", **JOBS[i])))

    run_threads(work, 4)
    expected = [lone("torus:1:0.3", job) for job in JOBS]
    for i, image in kept:
        np.testing.assert_array_equal(np.asarray(image), expected[i])


def test_threads_sharing_a_renderer_over_different_meshes_and_forget():
    # The renderer's mesh cache is filled, read and dropped (forget) from several threads.
    meshes = MESHES[:4]
    expected = {m: lone(m, JOBS[0]) for m in meshes}
    renderer = shadelab.Renderer()
    results = []
    stop = threading.Event()

    def work(i):
        if i == len(meshes):
            while not stop.is_set():
                renderer.forget()
                time.sleep(0.001)
            return
        for _ in range(6):
            results.append((meshes[i], np.array(renderer.render(meshes[i], **JOBS[0]))))

    forgetter = threading.Thread(target=work, args=(len(meshes),))
    forgetter.start()
    try:
        run_threads(work, len(meshes))
    finally:
        stop.set()
        forgetter.join()
    assert len(results) == 6 * len(meshes)
    for mesh, got in results:
        np.testing.assert_array_equal(got, expected[mesh], err_msg=mesh)


def test_errors_in_one_thread_leave_a_shared_renderer_working():
    # A call that fails (bad option, missing file, over a limit) must give the renderer back.
    renderer = shadelab.Renderer()
    expected = lone("sphere:12:24", JOBS[1])
    good, refused = [], []

    def work(i):
        for k in range(10):
            if i == 0:
                good.append(np.array(renderer.render("sphere:12:24", **JOBS[1])))
                continue
            bad = [dict(shading="phongg"), dict(size=(100000, 100000)), dict(ks=-1)][k % 3]
            mesh = "sphere:12:24" if k % 4 else "/nonexistent/mesh.obj"
            try:
                renderer.render(mesh, **bad)
            except shadelab.Error as e:
                refused.append(type(e))

    run_threads(work, 3)
    assert len(refused) == 20
    assert len(good) == 10
    for got in good:
        np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(np.asarray(renderer.render("sphere:12:24", **JOBS[1])),
                                  expected)
