"""Package discovery and the compiled kernels for setuptools (the rest of the metadata is in pyproject.toml).

Every package under strokefmt/ is found, none listed by hand; the tools
folder installs as the package strokefmt_tools.  The renderer's kernels
(strokefmt/kernels/csrc, plain C with POSIX threads) build into
strokefmt.kernels._native: compiled ahead of time, so a render pays no JIT.
"""

from glob import glob

from setuptools import Extension, find_packages, setup

kernels = Extension(
    "strokefmt.kernels._native",
    sources=sorted(glob("strokefmt/kernels/csrc/*.c")),
    depends=glob("strokefmt/kernels/csrc/*.h"),
    # no -ffast-math and no contraction into FMA: the 8-bit encoder gives the formula's bytes exactly; errno and
    # traps are never read, and without them the loops vectorize
    extra_compile_args=["-O3", "-std=c11", "-ffp-contract=off", "-fno-math-errno", "-fno-trapping-math", "-pthread",
                        "-D_GNU_SOURCE"],
    extra_link_args=["-pthread"],
)

setup(
    packages=[*find_packages(include=["strokefmt", "strokefmt.*"]), "strokefmt_tools"],
    package_dir={"strokefmt_tools": "tools"},
    ext_modules=[kernels],
)
