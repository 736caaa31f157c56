"""Map the repository's top-level folders onto the ``fltp`` package.

The product keeps ``model/``, ``fl/``, ``cosim/`` and ``scenarios/`` at the top of
the repository; installed, they are ``fltp.model``, ``fltp.fl`` and so on, so that
nothing as generic as ``model`` lands at the top of site-packages.

Data folders without ``__init__.py`` (``scenarios/grid``, ``fl/reference``) are listed as
namespace packages so setuptools installs their files without warning about them.
"""

from setuptools import find_namespace_packages, setup

FOLDERS = ("model", "fl", "cosim", "scenarios")
DATA = ["*.xml", "*.sumocfg", "*.toml", "*.json", "*.csv"]

found = find_namespace_packages(include=[*FOLDERS, *(f"{f}.*" for f in FOLDERS)], exclude=["*.__pycache__"])
packages = [f"fltp.{name}" for name in found]
package_dir = {f"fltp.{f}": f for f in FOLDERS}

setup(
    packages=packages,
    package_dir=package_dir,
    package_data={package: DATA for package in packages},
    include_package_data=True,
)
