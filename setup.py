"""pip's entry: builds the module target of the CMake project (glyphscan_python) and puts the package
(build/python/glyphscan as CMake assembles it) into the wheel. No download: CMake finds pybind11, NumPy and
the libraries installed by .ci/install-deps."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
# The one version, in CMakeLists.txt's project().
VERSION = re.search(r"project\(glyphscan VERSION ([0-9.]+)", (HERE / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(self.build_temp).resolve() / "cmake"
        subprocess.check_call(["cmake", "-S", str(HERE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release", "-DGLYPHSCAN_TESTS=OFF",
                               f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "glyphscan_python", "-j", str(os.cpu_count() or 1)])
        package = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        package.mkdir(parents=True, exist_ok=True)
        for item in (build / "python" / "glyphscan").iterdir():
            shutil.copy2(item, package / item.name)


setup(version=VERSION, packages=[], ext_modules=[Extension("glyphscan._glyphscan", sources=[])], cmdclass={"build_ext": CMakeBuild}, zip_safe=False)
