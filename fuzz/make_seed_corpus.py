#!/usr/bin/env python3
"""(Re)writes the seed files of fuzz/corpus/<target>/ from the project's own test data.

Seeds come from tests/data/good and tests/data/bad, the small mesh files of Debian's
assimp-testmodels and openscad-testing-data (when installed: ./scripts/setup.sh installs them),
the example scenes, and the TOML snippets written as string literals in the scene-file and CLI
tests. Files named regression-* (inputs that once crashed a target, see docs/robustness.md) are
never touched. Run it from anywhere; the output is deterministic, so re-running it changes
nothing unless the sources changed.
"""
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus")
PACKAGED = ["/usr/share/assimp/models", "/usr/share/openscad"]
MAX_PACKAGED_BYTES = 16 * 1024  # small seeds keep the fuzzers fast
MESH_TARGETS = {".obj": "fuzz_obj", ".ply": "fuzz_ply", ".stl": "fuzz_stl", ".off": "fuzz_off"}


def put(target, name, data):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def mesh_seeds():
    for kind in ("good", "bad"):
        folder = os.path.join(ROOT, "tests", "data", kind)
        for name in sorted(os.listdir(folder)):
            target = MESH_TARGETS.get(os.path.splitext(name)[1].lower())
            if target:
                with open(os.path.join(folder, name), "rb") as f:
                    put(target, f"{kind}-{name}", f.read())
    for top in PACKAGED:
        if not os.path.isdir(top):
            print(f"skipped {top}: not installed")
            continue
        package = "assimp" if "assimp" in top else "openscad"
        for folder, _, names in sorted(os.walk(top)):
            for name in sorted(names):
                path = os.path.join(folder, name)
                target = MESH_TARGETS.get(os.path.splitext(name)[1].lower())
                if not target or os.path.getsize(path) > MAX_PACKAGED_BYTES:
                    continue
                flat = os.path.relpath(path, top).replace(os.sep, "-")
                with open(path, "rb") as f:
                    put(target, f"{package}-{flat}", f.read())


# A C++ string literal: R"(...)" or "..." with escapes. Adjacent literals are one string.
LITERAL = re.compile(r'R"\((.*?)\)"|"((?:[^"\\\n]|\\.)*)"', re.S)
ESCAPES = {"n": "\n", "t": "\t", '"': '"', "\\": "\\", "'": "'", "r": "\r", "0": "\0"}


def literals(source):
    """Yields each group of adjacent string literals in source, concatenated and unescaped."""
    group, end = [], None
    for m in LITERAL.finditer(source):
        if group and source[end:m.start()].strip():
            yield "".join(group)
            group = []
        raw, plain = m.group(1), m.group(2)
        if raw is not None:
            group.append(raw)
        else:
            group.append(re.sub(r"\\(.)", lambda e: ESCAPES.get(e.group(1), e.group(1)), plain))
        end = m.end()
    if group:
        yield "".join(group)


def scene_seeds():
    examples = os.path.join(ROOT, "examples")
    for name in sorted(os.listdir(examples)):
        if name.endswith(".toml"):
            with open(os.path.join(examples, name), "rb") as f:
                put("fuzz_scene", f"example-{name}", f.read())
    seen = set()
    for test in ("tests/scene/scene_file_test.cpp", "tests/cli/cli_test.cpp"):
        with open(os.path.join(ROOT, test)) as f:
            source = f.read()
        for text in literals(source):
            # Scene text has a key = value or a [table]; messages and paths do not start so.
            if len(text) < 6 or "\n" not in text or not re.search(r"^\s*(\[|\w+\s*=)", text, re.M):
                continue
            if text in seen:
                continue
            seen.add(text)
            put("fuzz_scene", f"test-snippet-{len(seen):03d}.toml", text.encode())


# Command lines for fuzz_cli, one argument per line, from the README and the CLI tests.
CLI_SEEDS = {
    "demo": ["render", "-o", "demo.png"],
    "help": ["render", "--help"],
    "sphere-gouraud": ["render", "sphere:10:20", "--shading", "gouraud", "--color", "0.9,0.5,0.3",
                       "--shininess", "40", "--light", "position=3,4,5", "--light",
                       "position=-5,1,2 diffuse=0.15,0.25,0.6 specular=0.15,0.25,0.6 "
                       "attenuation=1,0.02,0.01", "-o", "sphere.png"],
    "bunny": ["render", "bunny.obj", "--ssaa", "2", "--srgb", "--ks", "0.3", "--shininess", "24",
              "-o", "bunny.png"],
    "bench": ["bench", "cube", "--size", "32x32", "--frames", "3", "--stats"],
    "huge-size": ["render", "cube", "--size", "100000x100000", "-o", "a.png"],
    "camera": ["render", "torus:1:0.3", "--eye", "0,2,5", "--target", "0,0,0", "--up", "0,1,0",
               "--fov", "60", "--near", "0.5", "--far", "50", "-o", "a.png"],
    "degenerate-camera": ["render", "cube", "--eye", "0,0,5", "--target", "0,0,5", "-o", "a.png"],
    "spot": ["render", "plane:8", "--light",
             "type=spot position=0,3,0 direction=0,-1,0 cutoff=25 exponent=4 intensity=0.8",
             "--light", "type=directional direction=1,-1,0", "--terms", "diffuse,specular",
             "--cull", "back", "--two-sided=off", "--output=a.png"],
    "options": ["render", "cube", "--normals", "angle", "--crease", "30", "--interpolation",
                "screen", "--specular", "blinn", "--background", "0.2", "--ambient", "0.1,0.1,0.2",
                "--ka", "0.2", "--kd", "0.6", "--ks", "0", "--emission", "0.1",
                "--specular-color", "1,0.9,0.8", "--threads", "3", "--srgb", "off", "-o",
                "a.png"],
    "typo": ["render", "cube", "--shadng", "flat", "-o", "a.png"],
    "end-of-options": ["render", "--", "-mesh.obj", "-o"],
}


def cli_seeds():
    for name, args in CLI_SEEDS.items():
        put("fuzz_cli", f"{name}.args", ("\n".join(args) + "\n").encode())


def main():
    for target in list(MESH_TARGETS.values()) + ["fuzz_scene", "fuzz_cli"]:
        folder = os.path.join(CORPUS, target)
        if os.path.isdir(folder):
            for name in os.listdir(folder):
                if not name.startswith("regression-"):
                    os.remove(os.path.join(folder, name))
    mesh_seeds()
    scene_seeds()
    cli_seeds()
    for target in sorted(os.listdir(CORPUS)):
        print(f"{target}: {len(os.listdir(os.path.join(CORPUS, target)))} files")


if __name__ == "__main__":
    main()
