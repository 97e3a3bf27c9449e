"""What the gallery scripts share: running a tool the way a user runs it, and a picture as a tile of a row."""

import subprocess
import sys
from pathlib import Path

import numpy as np
from PIL import Image

HERE = Path(__file__).resolve().parent
OUT = HERE / "gallery"
#: The tools of the Python running the script (the project's venv).
BIN = Path(sys.executable).parent


def run(*cmd):
    subprocess.run([str(c) for c in cmd], check=True)


def tile(path, width: int) -> np.ndarray:
    """The picture at ``path`` as RGB, ``width`` pixels wide."""
    img = Image.open(path).convert("RGB")
    return np.asarray(img.resize((width, round(img.height * width / img.width)), Image.LANCZOS))
