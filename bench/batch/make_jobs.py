"""Writes the batch benchmark's job sets into a folder (run.sh calls it; it can be run alone):

  thumbs.jsonl   the 200 thumbnails: 20 meshes (glmark2's bunny, assimp's and openscad's test
                 models in OBJ, PLY, STL and OFF) x 10 views (5 azimuths x 2 elevations), 256x256
  loop.sh        the same 200 jobs as a shell loop of `shadelab render` processes
  f3d.tsv        a subset (one view of every mesh, views varied): mesh, azimuth, elevation, output
  heavy.jsonl    jobs of 50 ms or more each (the bunny at 1920x1080 with --ssaa 2), for --shard
  big.jsonl      10,000 jobs: the 200 cycled, each cycle under its own sub-folder (memory)

  /usr/bin/python3 bench/batch/make_jobs.py DIR [--heavy N] [--big N]

Mesh paths are absolute, so the files work from any folder. The meshes come from Debian
packages that scripts/setup.sh installs (glmark2-data, assimp-testmodels, openscad-testing-data);
a missing one stops the script with its package's name."""

import argparse
import json
import os
import shlex
import sys

ASSIMP = "/usr/share/assimp/models"
OPENSCAD = "/usr/share/openscad/testdata"
# (path, Debian package). Chosen among the packages' models that `shadelab render` reads without
# an error or a warning (the others are the packages' deliberately broken files, point clouds and
# lines): every format, sizes from 12 to 69,666 triangles.
MESHES = [
    ("/usr/share/glmark2/models/bunny.obj", "glmark2-data"),
    (f"{ASSIMP}/OBJ/WusonOBJ.obj", "assimp-testmodels"),
    (f"{ASSIMP}/OBJ/spider.obj", "assimp-testmodels"),
    (f"{ASSIMP}/OBJ/regr01.obj", "assimp-testmodels"),
    (f"{ASSIMP}/OBJ/box.obj", "assimp-testmodels"),
    (f"{ASSIMP}/OBJ/concave_polygon.obj", "assimp-testmodels"),
    (f"{ASSIMP}/OFF/Wuson.off", "assimp-testmodels"),
    (f"{ASSIMP}/OFF/Cube.off", "assimp-testmodels"),
    (f"{ASSIMP}/PLY/Wuson.ply", "assimp-testmodels"),
    (f"{ASSIMP}/PLY/cube_binary.ply", "assimp-testmodels"),
    (f"{ASSIMP}/STL/3DSMaxExport.STL", "assimp-testmodels"),
    (f"{ASSIMP}/STL/Spider_binary.stl", "assimp-testmodels"),
    (f"{ASSIMP}/STL/sphereWithHole.stl", "assimp-testmodels"),
    (f"{ASSIMP}/STL/Wuson.stl", "assimp-testmodels"),
    (f"{OPENSCAD}/stl/adns2610_dev_circuit_inv.stl", "openscad-testing-data"),
    (f"{OPENSCAD}/scad/misc/bad-stl-tardis.stl", "openscad-testing-data"),
    (f"{OPENSCAD}/scad/misc/bad-stl-wing.stl", "openscad-testing-data"),
    (f"{OPENSCAD}/scad/misc/bad-stl-pcbvicebar.stl", "openscad-testing-data"),
    (f"{OPENSCAD}/scad/bugs/issue945e.stl", "openscad-testing-data"),
    (f"{OPENSCAD}/scad/3D/features/import.stl", "openscad-testing-data"),
]
AZIMUTHS = [0, 72, 144, 216, 288]
ELEVATIONS = [15, 45]
SIZE = "256x256"


def mesh_name(path):
    """A folder name for the mesh's images: its stem and format ("Wuson_ply")."""
    stem, ext = os.path.splitext(os.path.basename(path))
    return f"{stem}_{ext[1:].lower()}"


def thumbnails():
    """The 200 jobs as dicts (keys as a JSON Lines job), mesh-major."""
    jobs = []
    for path, _ in MESHES:
        for elevation in ELEVATIONS:
            for azimuth in AZIMUTHS:
                jobs.append({"mesh": path, "size": SIZE, "azimuth": azimuth,
                             "elevation": elevation,
                             "output": f"{mesh_name(path)}/az{azimuth:03}_el{elevation:02}.png"})
    return jobs


def render_args(job):
    """`shadelab render`'s arguments for a job, without -o (values as the CLI's text)."""
    return [job["mesh"]] + [a for k in ("size", "azimuth", "elevation", "ssaa")
                            if k in job for a in (f"--{k}", str(job[k]))]


def write_jsonl(path, jobs):
    with open(path, "w") as f:
        for job in jobs:
            f.write(json.dumps(job, separators=(",", ":")) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("dir")
    p.add_argument("--heavy", type=int, default=40, help="jobs in heavy.jsonl [40]")
    p.add_argument("--big", type=int, default=10000, help="jobs in big.jsonl [10000]")
    a = p.parse_args()
    missing = sorted({pkg for path, pkg in MESHES if not os.path.isfile(path)})
    if missing:
        sys.exit(f"make_jobs.py: meshes missing; install the Debian packages {' '.join(missing)}")
    os.makedirs(a.dir, exist_ok=True)
    jobs = thumbnails()
    assert len({mesh_name(m) for m, _ in MESHES}) == len(MESHES), "two meshes share a folder"
    write_jsonl(os.path.join(a.dir, "thumbs.jsonl"), jobs)

    # The loop a user would write: one process per image into the same folder layout, SHADELAB
    # and OUT from the environment. `bash loop.sh I N` runs only the jobs with index % N == I,
    # so that two loops at once (0 2 and 1 2) use both cores without an extra process per job.
    with open(os.path.join(a.dir, "loop.sh"), "w") as f:
        f.write("# 200 `shadelab render` processes, one per thumbnail: "
                "SHADELAB=... OUT=... bash loop.sh [I N]\n"
                "set -e\nshard=${1:-0} shards=${2:-1} i=0\n"
                'job() { if [ $((i++ % shards)) -eq "$shard" ]; then "$SHADELAB" render "$@"; fi; }\n')
        for d in sorted({os.path.dirname(j["output"]) for j in jobs}):
            f.write(f'mkdir -p "$OUT"/{shlex.quote(d)}\n')
        for job in jobs:
            args = " ".join(shlex.quote(x) for x in render_args(job))
            f.write(f'job {args} -o "$OUT"/{shlex.quote(job["output"])}\n')

    # One view of every mesh for f3d, the view moving along the list so all ten appear.
    views = len(AZIMUTHS) * len(ELEVATIONS)
    with open(os.path.join(a.dir, "f3d.tsv"), "w") as f:
        for m in range(len(MESHES)):
            job = jobs[m * views + m % views]
            f.write(f"{job['mesh']}\t{job['azimuth']}\t{job['elevation']}\t"
                    f"{job['output'].replace('/', '_')}\n")

    # Jobs of 50 ms or more each: the bunny at full HD with 2x2 samples, turned.
    bunny = MESHES[0][0]
    write_jsonl(os.path.join(a.dir, "heavy.jsonl"),
                [{"mesh": bunny, "size": "1920x1080", "ssaa": 2, "azimuth": 9 * i,
                  "elevation": 20, "output": f"heavy/{i:03}.png"} for i in range(a.heavy)])

    write_jsonl(os.path.join(a.dir, "big.jsonl"),
                [dict(jobs[i % len(jobs)], output=f"r{i // len(jobs):03}/{jobs[i % len(jobs)]['output']}")
                 for i in range(a.big)])


if __name__ == "__main__":
    main()
