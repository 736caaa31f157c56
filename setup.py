"""Map the repository's top-level folders onto the ``fltp`` package.

The product keeps ``model/``, ``fl/``, ``cosim/`` and ``scenarios/`` at the top of
the repository; installed, they are ``fltp.model``, ``fltp.fl`` and so on, so that
nothing as generic as ``model`` lands at the top of site-packages.
"""

from setuptools import find_packages, setup

FOLDERS = ("model", "fl", "cosim", "scenarios")

packages = [
    f"fltp.{name}" for name in find_packages(include=list(FOLDERS) + [f"{f}.*" for f in FOLDERS])
]
package_dir = {f"fltp.{f}": f for f in FOLDERS}

setup(
    packages=packages,
    package_dir=package_dir,
    package_data={
        "fltp.scenarios": ["**/*.xml", "**/*.sumocfg", "**/*.toml", "**/*.json"],
        "fltp.fl": ["reference/*.csv"],
    },
    include_package_data=True,
)
