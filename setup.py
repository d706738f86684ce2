"""Builds the Python package arisim for `pip install .` (pyproject.toml):
configures the repository with CMake for this interpreter, builds the target
arisim_python (the compiled module arisim._arisim) and packages it with
python/arisim/*.py.

Environment: ARISIM_CMAKE_BUILD_DIR (default build-pip/ in the repository;
an existing build tree such as build/ is reused), ARISIM_BUILD_JOBS (default 2),
CMAKE_CXX_COMPILER_LAUNCHER=ccache for a faster rebuild."""
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SRC = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.abspath(os.environ.get("ARISIM_CMAKE_BUILD_DIR", os.path.join(SRC, "build-pip")))
        jobs = os.environ.get("ARISIM_BUILD_JOBS", "2")
        subprocess.check_call(["cmake", "-S", SRC, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                               "-DARISIM_PYTHON=" + sys.executable])
        subprocess.check_call(["cmake", "--build", build, "-j", jobs, "--target", "arisim_python"])
        built = os.path.join(build, "python", "arisim")
        so = [f for f in os.listdir(built) if f.startswith("_arisim.") and f.endswith(".so")]
        if not so:
            raise RuntimeError("CMake built no arisim/_arisim*.so in %s (see the configure output: "
                               "the package needs numpy, pybind11 and the Python headers)" % built)
        dest = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copyfile(os.path.join(built, so[0]), dest)


# setuptools' own build and egg-info folders out of the way of CMake's build/
os.makedirs(os.path.join(SRC, "build-pip"), exist_ok=True)
setup(
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")}, "egg_info": {"egg_base": "build-pip"}},
    packages=["arisim"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("arisim._arisim")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
