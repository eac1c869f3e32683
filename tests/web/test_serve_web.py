"""scripts/serve_web.py: the headers that make the page cross-origin isolated, the MIME types
the browser insists on, and that nothing outside the served folder can be read.

The tests start the real server on a free port of 127.0.0.1 (port 0; the URL is its first line
of output) over a small site made in a temporary folder, and stop it by its PID (SIGTERM, which
must end it with exit code 0)."""

import http.client
import os
import signal
import subprocess
import sys
import urllib.parse

import pytest

SOURCE_DIR = os.environ.get(
    "SHADELAB_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
SERVER = os.path.join(SOURCE_DIR, "scripts", "serve_web.py")
SECRET = "not for the browser"


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("site")
    root = tmp_path / "web"
    (root / "files").mkdir(parents=True)
    (root / "empty").mkdir()
    (root / "index.html").write_text("<!doctype html><title>page</title>")
    (root / "main.js").write_text("export const x = 1;")
    (root / "worker.mjs").write_text("self.onmessage = () => {};")
    (root / "shadelab.wasm").write_bytes(b"\0asm\1\0\0\0")
    (root / "figures.json").write_text("[]")
    (root / "files" / "cube.obj").write_text("v 0 0 0\n")
    (tmp_path / "secret.txt").write_text(SECRET)
    return root


def start(*args):
    process = subprocess.Popen([sys.executable, SERVER, "--port", "0", *args],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url = process.stdout.readline().strip()
    assert url.startswith("http://127.0.0.1:"), (url, process.stderr.read())
    return process, urllib.parse.urlsplit(url)


@pytest.fixture(scope="module")
def server(site):
    process, url = start(str(site))
    yield url
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=20) == 0


def get(url, path):
    """The status, headers and body of GET path, the path sent exactly as given (no
    normalisation of ".." by the client)."""
    connection = http.client.HTTPConnection(url.hostname, url.port, timeout=20)
    try:
        connection.request("GET", path)
        response = connection.getresponse()
        return response.status, response.headers, response.read()
    finally:
        connection.close()


def test_prints_its_url_and_listens_on_loopback_only(site):
    process, url = start(str(site))
    try:
        assert url.hostname == "127.0.0.1" and url.port > 0 and url.path == "/"
        status, _, body = get(url, "/")
        assert status == 200 and body == b"<!doctype html><title>page</title>"
    finally:
        process.send_signal(signal.SIGTERM)
        assert process.wait(timeout=20) == 0


@pytest.mark.parametrize("path", ["/", "/index.html", "/main.js", "/shadelab.wasm",
                                  "/files/cube.obj"])
def test_isolation_headers_on_every_file_by_default(server, path):
    status, headers, _ = get(server, path)
    assert status == 200
    assert headers["Cross-Origin-Opener-Policy"] == "same-origin"
    assert headers["Cross-Origin-Embedder-Policy"] == "require-corp"
    assert headers["Cross-Origin-Resource-Policy"] == "same-origin"


def test_plain_sends_no_isolation_headers(site):
    process, url = start("--plain", str(site))
    try:
        status, headers, body = get(url, "/main.js")
        assert status == 200 and body == b"export const x = 1;"
        assert "Cross-Origin-Opener-Policy" not in headers
        assert "Cross-Origin-Embedder-Policy" not in headers
    finally:
        process.send_signal(signal.SIGTERM)
        assert process.wait(timeout=20) == 0


@pytest.mark.parametrize("path,mime", [
    ("/shadelab.wasm", "application/wasm"),
    ("/main.js", "text/javascript"),
    ("/worker.mjs", "text/javascript"),
    ("/index.html", "text/html"),
    ("/figures.json", "application/json"),
])
def test_mime_types_the_browser_requires(server, path, mime):
    status, headers, _ = get(server, path)
    assert status == 200
    assert headers.get_content_type() == mime


@pytest.mark.parametrize("path", [
    "/../secret.txt",
    "/files/../../secret.txt",
    "/%2e%2e/secret.txt",
    "/%2E%2E%2Fsecret.txt",
    "/files/%2e%2e/%2e%2e/secret.txt",
    "/..%5csecret.txt",
    "//secret.txt",
])
def test_no_file_outside_the_site(server, path):
    status, _, body = get(server, path)
    assert status == 404
    assert SECRET.encode() not in body


def test_a_folder_shows_no_listing(server):
    status, _, body = get(server, "/empty/")
    assert status == 404
    status, _, body = get(server, "/files/")
    assert status == 404 and b"cube.obj" not in body


def test_a_missing_site_names_the_build_command():
    result = subprocess.run([sys.executable, SERVER, "--port", "0",
                             os.path.join(SOURCE_DIR, "no-such-folder")],
                            capture_output=True, text=True, timeout=20)
    assert result.returncode == 2
    assert "holds no index.html (./scripts/build_web.sh builds" in result.stderr
    assert result.stdout == ""
