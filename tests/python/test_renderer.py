"""shadelab.Renderer: the frames render() gives, from reused buffers; data images; scenes;
exceptions; the GIL released while rendering; two threads on one renderer."""

import os
import subprocess
import threading
import time
import warnings

import numpy as np
import pytest

import shadelab

CLI = os.environ.get("SHADELAB_CLI", "shadelab")
SOURCE = os.environ.get("SHADELAB_SOURCE_DIR", ".")


def test_a_sweep_over_shininess_gives_renders_images():
    renderer = shadelab.Renderer()
    for n in (1.0, 8.0, 64.0, 200.0):
        swept = renderer.render("sphere:16:32", shininess=n, ks=0.9, size=(96, 72))
        assert np.array_equal(swept, shadelab.render("sphere:16:32", shininess=n, ks=0.9,
                                                     size=(96, 72)))
    # The sweep changes the image, so the comparison above can fail.
    assert not np.array_equal(renderer.render("sphere:16:32", shininess=1.0, ks=0.9),
                              renderer.render("sphere:16:32", shininess=64.0, ks=0.9))


def test_a_freed_image_gives_its_buffer_to_the_next_frame():
    renderer = shadelab.Renderer()
    addresses = []
    image = None
    for _ in range(6):
        image = renderer.render("cube", size=(64, 48))
        addresses.append(image.__array_interface__["data"][0])
    # The previous frame is alive while the next renders, so two buffers take turns.
    assert len(set(addresses)) == 2
    assert addresses[0::2] == [addresses[0]] * 3 and addresses[1::2] == [addresses[1]] * 3


def test_a_mesh_file_changed_on_disk_is_read_again(tmp_path):
    path = tmp_path / "tri.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    renderer = shadelab.Renderer()
    first = renderer.render(path, size=(48, 36))
    path.write_text("v 0 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 2 4 3\n")
    second = renderer.render(path, size=(48, 36))
    assert not np.array_equal(first, second)
    assert np.array_equal(second, shadelab.render(path, size=(48, 36)))


def test_an_image_outliving_its_renderer_stays_valid():
    renderer = shadelab.Renderer()
    image = renderer.render("cube", size=(32, 24))
    copy = np.array(image)
    del renderer
    assert np.array_equal(image, copy)
    del image


def test_frame_arrays_equal_the_clis_npy_files(tmp_path):
    flags = ["sphere:16:32", "--size", "80x60", "--ssaa", "2"]
    subprocess.run([CLI, "render", *flags, "-o", str(tmp_path / "c.png"),
                    "--depth", str(tmp_path / "d.npy"), "--normal", str(tmp_path / "n.npy"),
                    "--object-id", str(tmp_path / "o.npy")], check=True)
    frame = shadelab.render("sphere:16:32", size=(80, 60), ssaa=2, depth=True, normal=True,
                            object_id=True)
    assert isinstance(frame, shadelab.Frame)
    for name, dtype, shape in (("depth", np.float32, (60, 80)), ("normal", np.float32, (60, 80, 3)),
                               ("object_id", np.int32, (60, 80))):
        array = getattr(frame, name)
        assert array.dtype == dtype and array.shape == shape
        expected = np.load(tmp_path / f"{name[0]}.npy")
        assert expected.dtype == array.dtype
        assert np.array_equal(array, expected)
    assert np.isinf(frame.depth).any() and (frame.object_id == -1).any()
    only = shadelab.render("sphere:16:32", size=(80, 60), ssaa=2, depth=True)
    assert only.normal is None and only.object_id is None


def test_a_depth_path_writes_the_file_as_the_cli(tmp_path):
    shadelab.render("cube", size=(40, 30), depth=tmp_path / "py.npy")
    subprocess.run([CLI, "render", "cube", "--size", "40x30", "-o", str(tmp_path / "c.png"),
                    "--depth", str(tmp_path / "cli.npy")], check=True)
    assert (tmp_path / "py.npy").read_bytes() == (tmp_path / "cli.npy").read_bytes()


def test_a_scene_saved_and_loaded_renders_the_same(tmp_path):
    demo = shadelab.Scene.demo()
    assert demo.objects and "Scene" in repr(demo)
    demo.save(tmp_path / "demo.toml")
    loaded = shadelab.Scene.load(tmp_path / "demo.toml")
    assert loaded.objects == demo.objects and loaded.to_toml() == demo.to_toml()
    assert np.array_equal(shadelab.render(loaded, size=(100, 75)),
                          shadelab.render(None, size=(100, 75)))
    # Options apply over the scene as flags over --scene.
    assert np.array_equal(shadelab.render(loaded, shading="flat", size=(100, 75)),
                          shadelab.render(str(tmp_path / "demo.toml"), shading="flat",
                                          size=(100, 75)))


@pytest.mark.parametrize(
    "call, error, bases, message",
    [
        (lambda: shadelab.render(shadng="flat"), shadelab.UsageError, (ValueError,),
         "unknown option 'shadng' (did you mean 'shading'?)"),
        (lambda: shadelab.render(shading="glossy"), shadelab.UsageError, (ValueError,),
         "--shading: "),
        (lambda: shadelab.render(mesh="cube"), shadelab.UsageError, (ValueError,),
         "unknown option 'mesh' (the mesh is the first argument"),
        (lambda: shadelab.render(light={"positon": (1, 2, 3)}), shadelab.UsageError,
         (ValueError,), "--light: unknown key 'positon'"),
        (lambda: shadelab.render(size=(64, 48, 2)), shadelab.UsageError, (ValueError,),
         "size: expected (width, height) or 'WxH', got (64, 48, 2)"),
        (lambda: shadelab.render(object, size=(8, 8)), shadelab.UsageError, (ValueError,),
         "mesh: expected None, a path"),
        (lambda: shadelab.render(two_sided=3), shadelab.UsageError, (ValueError,),
         "two_sided: expected True or False (or on|off), got 3"),
        (lambda: shadelab.render("no/such/mesh.obj"), shadelab.InputError, (),
         "no/such/mesh.obj: cannot open"),
        (lambda: shadelab.render(size=(20000, 10)), shadelab.LimitError, (),
         "--size: 20000x10 is over the limit of 16384 pixels per side"),
        (lambda: shadelab.save_image(np.zeros((4, 4, 3), np.uint8), "/no/such/dir/x.png"),
         shadelab.OutputError, (OSError,), "/no/such/dir/x.png"),
        (lambda: shadelab.save_image(np.zeros((4, 4), np.uint8), "x.png"), shadelab.UsageError,
         (ValueError,), "image: expected shape (H, W, 3) or (H, W, 4), got [4, 4]"),
        (lambda: shadelab.save_image(np.zeros((4, 4, 4), np.uint8), "x.jpg"),
         shadelab.UsageError, (ValueError,), "x.jpg: an (H, W, 4) image needs PNG"),
        (lambda: shadelab.save_image(np.zeros((0, 4, 3), np.uint8), "x.png"),
         shadelab.UsageError, (ValueError,), "image: 4x0 has no pixels"),
        (lambda: shadelab.save_image(np.zeros((4, 4, 3), np.float32), "x.png"),
         shadelab.UsageError, (ValueError,), "image: expected a uint8 array, got dtype float32"),
        (lambda: shadelab.render(ssaa=2.5), shadelab.UsageError, (ValueError,),
         "--ssaa: expected a whole number, got '2.5'"),
        (lambda: shadelab.Scene.load("no/such/scene.toml"), shadelab.InputError, (),
         "no/such/scene.toml"),
    ],
)
def test_each_exception_class_carries_the_message(call, error, bases, message):
    with pytest.raises(error) as caught:
        call()
    assert isinstance(caught.value, shadelab.Error)
    for base in bases:
        assert isinstance(caught.value, base)
    assert message in str(caught.value)


def test_the_gil_is_released_while_rendering():
    renderer = shadelab.Renderer()
    renderer.render("sphere:64:128", size=(320, 240))  # warm up
    counted = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            counted[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.05)
    before = counted[0]
    start = time.perf_counter()
    renderer.render("sphere:64:128", size=(1920, 1080), ssaa=4)
    seconds = time.perf_counter() - start
    during = counted[0] - before
    done.set()
    counter.join()
    # A thread that never ran during a render that took this long would count nothing.
    assert seconds > 0.02
    assert during > 1000


def test_two_threads_on_one_renderer_get_correct_images():
    renderer = shadelab.Renderer()
    expected = {n: shadelab.render("torus:1:0.3", shininess=n, ks=0.8, size=(120, 90))
                for n in (4.0, 96.0)}
    failures = []

    def work(n):
        for _ in range(8):
            image = renderer.render("torus:1:0.3", shininess=n, ks=0.8, size=(120, 90))
            if not np.array_equal(image, expected[n]):
                failures.append(n)

    threads = [threading.Thread(target=work, args=(n,)) for n in expected]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []


def test_render_from_two_threads_at_once_gives_correct_images():
    expected = {s: shadelab.render("sphere:24:48", shading=s, size=(120, 90))
                for s in ("flat", "phong")}
    failures = []

    def work(shading):
        for _ in range(6):
            image = shadelab.render("sphere:24:48", shading=shading, size=(120, 90))
            if not np.array_equal(image, expected[shading]):
                failures.append(shading)

    threads = [threading.Thread(target=work, args=(s,)) for s in expected]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []


def test_mesh_warnings_go_to_python_warnings(tmp_path):
    path = tmp_path / "tri.obj"
    path.write_text("mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    completed = subprocess.run([CLI, "render", str(path), "-o", str(tmp_path / "c.png")],
                               capture_output=True, text=True, check=True)
    assert completed.stderr.startswith("warning: ")
    expected = completed.stderr[len("warning: "):].splitlines()[0]
    with pytest.warns(shadelab.MeshWarning) as record:
        shadelab.render(path)
    assert [str(w.message) for w in record] == [expected]
    # A Renderer warns when it reads the file, not again for the mesh it kept.
    renderer = shadelab.Renderer()
    with pytest.warns(shadelab.MeshWarning):
        renderer.render(path)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        renderer.render(path)
