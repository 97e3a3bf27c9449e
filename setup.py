"""Package discovery for setuptools (the rest of the metadata is in pyproject.toml).

Every package under strokefmt/ is found, none listed by hand; the tools
folder installs as the package strokefmt_tools.
"""

from setuptools import find_packages, setup

setup(
    packages=[*find_packages(include=["strokefmt", "strokefmt.*"]), "strokefmt_tools"],
    package_dir={"strokefmt_tools": "tools"},
)
