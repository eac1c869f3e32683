#!/usr/bin/env python3
"""Serves the web build (build/web/, made by ./scripts/build_web.sh) on 127.0.0.1.

    ./scripts/serve_web.py                  # http://127.0.0.1:8000/, cross-origin isolated
    ./scripts/serve_web.py --port 0         # any free port
    ./scripts/serve_web.py --plain          # without the isolation headers
    ./scripts/serve_web.py --port 8080 DIR  # another folder

The first line printed is the URL and nothing else, so that a test that starts the server on
port 0 reads where it listens from it. By default every response carries the two headers that
make the page cross-origin isolated (Cross-Origin-Opener-Policy: same-origin,
Cross-Origin-Embedder-Policy: require-corp), without which a browser gives the page no
SharedArrayBuffer and so no threaded build; --plain leaves them out, as an ordinary static host
does, and the page falls back to the single-threaded build. Only files under DIR are served
(a folder shows its index.html, never a listing), with the MIME types the page needs
(application/wasm for WebAssembly.instantiateStreaming, text/javascript for ES modules).
SIGTERM and Ctrl-C stop it with exit code 0.
"""

import argparse
import http.server
import os
import signal
import sys
import urllib.parse

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DIR = os.path.join(REPO, "build", "web")

# The types the site needs, set here rather than taken from the system's mime.types, which
# differ between machines (Debian's maps .js to application/javascript and has no .mjs or .wasm).
MIME_TYPES = {
    ".html": "text/html; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".mjs": "text/javascript; charset=utf-8",
    ".json": "application/json",
    ".wasm": "application/wasm",
    ".png": "image/png",
    ".svg": "image/svg+xml",
    ".ico": "image/x-icon",
    ".txt": "text/plain; charset=utf-8",
    ".md": "text/plain; charset=utf-8",
    ".toml": "text/plain; charset=utf-8",
    ".obj": "text/plain; charset=utf-8",
    ".mtl": "text/plain; charset=utf-8",
    ".off": "text/plain; charset=utf-8",
}

ISOLATION_HEADERS = {
    "Cross-Origin-Opener-Policy": "same-origin",
    "Cross-Origin-Embedder-Policy": "require-corp",
}


class SiteHandler(http.server.SimpleHTTPRequestHandler):
    """Serves one folder: files under it, index.html for a folder, 404 for anything else."""

    isolated = True
    verbose = False
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, **MIME_TYPES}

    def translate_path(self, path):
        # Unlike the base class, which drops ".." segments and serves what remains, a request
        # naming a parent folder gets no file at all: None makes send_head answer 404.
        path = urllib.parse.unquote(path.split("?", 1)[0].split("#", 1)[0], errors="strict")
        parts = [part for part in path.split("/") if part not in ("", ".")]
        if any(part == ".." or "\\" in part or "\0" in part for part in parts):
            return None
        root = os.path.abspath(self.directory)
        full = os.path.join(root, *parts)
        if os.path.commonpath([root, full]) != root:
            return None
        if path.endswith("/") and parts:
            full += "/"
        return full

    def send_head(self):
        try:
            path = self.translate_path(self.path)
        except UnicodeDecodeError:
            path = None
        if path is None:
            self.send_error(404, "Not found")
            return None
        if os.path.isdir(path):
            if not self.path.split("?", 1)[0].endswith("/"):
                # The base class redirects "/dir" to "/dir/" so that relative links resolve.
                return super().send_head()
            if not os.path.isfile(os.path.join(path, "index.html")):
                self.send_error(404, "Not found")
                return None
        return super().send_head()

    def list_directory(self, path):
        self.send_error(404, "Not found")
        return None

    def end_headers(self):
        if self.isolated:
            for name, value in ISOLATION_HEADERS.items():
                self.send_header(name, value)
        # With require-corp every resource the page loads must allow being embedded; the site's
        # own files are same-origin, and saying so also covers the workers' imports.
        self.send_header("Cross-Origin-Resource-Policy", "same-origin")
        # A rebuilt site is seen at the next reload, never an old module beside a new page.
        self.send_header("Cache-Control", "no-cache")
        super().end_headers()

    def log_message(self, format, *args):  # noqa: A002 (the base class's name)
        if self.verbose:
            super().log_message(format, *args)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", nargs="?", default=DEFAULT_DIR,
                        help="the folder to serve (default: build/web of this checkout)")
    parser.add_argument("--port", type=int, default=8000,
                        help="the port on 127.0.0.1 (0: any free port; default 8000)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--isolated", dest="isolated", action="store_true", default=True,
                      help="send the cross-origin isolation headers (the default)")
    mode.add_argument("--plain", dest="isolated", action="store_false",
                      help="send no isolation headers, as a plain static host")
    parser.add_argument("--verbose", action="store_true", help="log every request to stderr")
    args = parser.parse_args(argv)

    site = os.path.abspath(args.dir)
    if not os.path.isfile(os.path.join(site, "index.html")):
        print(f"serve_web.py: {site} holds no index.html (./scripts/build_web.sh builds the "
              "site into build/web)", file=sys.stderr)
        return 2

    handler = type("Handler", (SiteHandler,), {"isolated": args.isolated,
                                               "verbose": args.verbose})

    def make_handler(*handler_args, **kwargs):
        return handler(*handler_args, directory=site, **kwargs)

    try:
        server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), make_handler)
    except OSError as error:
        print(f"serve_web.py: cannot listen on 127.0.0.1:{args.port}: {error.strerror}",
              file=sys.stderr)
        return 2
    server.daemon_threads = True

    def stop(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, stop)
    port = server.server_address[1]
    print(f"http://127.0.0.1:{port}/", flush=True)
    mode_text = "cross-origin isolated" if args.isolated else "plain (not isolated)"
    print(f"serving {site}, {mode_text}; Ctrl-C stops", file=sys.stderr, flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
