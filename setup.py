"""Builds the extension shadelab._shadelab with CMake (pyproject.toml has the metadata).

The build_ext step configures the project with only the Python module on (no tests, benchmarks
or viewer) in build/python-setuptools/cmake and builds the target shadelab_python, or, when
SHADELAB_CMAKE_BUILD_DIR names an existing CMake build folder (scripts/setup.sh passes
build/release), builds that target there, so that nothing is compiled twice.
"""

import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
# setup.cfg's egg_base must exist before egg_info runs.
os.makedirs(os.path.join(ROOT, "build", "python-setuptools"), exist_ok=True)


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as file:
        return re.search(r"project\(shadelab VERSION ([0-9.]+)", file.read()).group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("SHADELAB_CMAKE_BUILD_DIR")
        if build_dir:
            build_dir = os.path.abspath(build_dir)
            if not os.path.isfile(os.path.join(build_dir, "CMakeCache.txt")):
                sys.exit(f"SHADELAB_CMAKE_BUILD_DIR={build_dir} is not a configured CMake build "
                         "folder (configure it with -DSHADELAB_PYTHON=ON first)")
        else:
            build_dir = os.path.join(ROOT, "build", "python-setuptools", "cmake")
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(
                ["cmake", "-S", ROOT, "-B", build_dir, *generator, "-DCMAKE_BUILD_TYPE=Release",
                 "-DSHADELAB_PYTHON=ON", "-DSHADELAB_BUILD_TESTS=OFF",
                 "-DSHADELAB_BUILD_BENCH=OFF", "-DSHADELAB_VIEWER=OFF",
                 f"-DPython3_EXECUTABLE={sys.executable}"],
                check=True)
        jobs = [f"-j{self.parallel}"] if self.parallel else []
        subprocess.run(["cmake", "--build", build_dir, "--target", "shadelab_python", *jobs],
                       check=True)
        built = glob.glob(os.path.join(build_dir, "python", "shadelab", "_shadelab*.so"))
        if len(built) != 1:
            sys.exit(f"expected one _shadelab module in {build_dir}/python/shadelab, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=project_version(),
    package_dir={"": "python"},
    packages=["shadelab"],
    package_data={"shadelab": ["py.typed", "*.pyi"]},
    ext_modules=[CMakeExtension("shadelab._shadelab")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
