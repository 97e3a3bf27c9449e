"""The house's rules, measured (docs/ARCHITECTURE.md): imports only go down the layers and never sideways
between methods, modules stay under 400 lines and functions under 60, and the tools hold no numpy arithmetic."""

import ast
from pathlib import Path

from conftest import ROOT

#: Each folder's layer; a module may import from its own layer (same folder) and the layers below it.
LAYERS = {"format": 0, "kernels": 0, "web": 0, "interop": 1, "imaging": 1, "ops": 1, "render": 2, "methods": 3, "cli": 4}
#: What each layer may import besides itself.
ALLOWED = {"format": set(), "kernels": set(), "web": set(), "interop": {"format"}, "imaging": {"format", "kernels"},
           "ops": {"format"},
           "render": {"format", "imaging", "kernels", "web"},
           "methods": {"format", "kernels", "imaging", "ops", "render", "interop"},
           "cli": {"format", "kernels", "imaging", "ops", "render", "interop", "methods"}}
MAX_MODULE_LINES = 400
MAX_FUNCTION_LINES = 60


def modules():
    return sorted(p for p in (ROOT / "strokefmt").rglob("*.py"))


def folder_of(module: str) -> tuple:
    """(layer folder, method or None) of a dotted strokefmt module name; the method is the folder under
    strokefmt/methods/ (None for the modules beside those folders, which dispatch among the methods)."""
    parts = module.split(".")
    if len(parts) < 2 or parts[1] not in LAYERS:
        return (None, None)
    in_method = parts[1] == "methods" and len(parts) >= 3 and (ROOT / "strokefmt" / "methods" / parts[2]).is_dir()
    return (parts[1], parts[2] if in_method else None)


def imports_of(path: Path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            yield node.lineno, node.module, names
        elif isinstance(node, ast.Import):
            for a in node.names:
                yield node.lineno, a.name, [a.name]
        elif isinstance(node, ast.ImportFrom) and node.level:
            yield node.lineno, "." * node.level + (node.module or ""), []


def test_imports_go_down_the_layers_and_never_between_methods():
    wrong = []
    for path in modules():
        module = ".".join(path.relative_to(ROOT).with_suffix("").parts)
        layer, method = folder_of(module)
        if layer is None:
            continue
        for line, target, names in imports_of(path):
            where = f"{path.relative_to(ROOT)}:{line} imports {target}"
            if target.startswith("."):
                wrong.append(f"{where} (relative: write strokefmt.LAYER.MODULE)")
                continue
            if not target.startswith("strokefmt.") or target == "strokefmt._version":
                continue
            to_layer, to_method = folder_of(target)
            if to_layer is None:
                wrong.append(f"{where} (not in a layer)")
            elif to_layer != layer and to_layer not in ALLOWED[layer]:
                wrong.append(f"{where} (upward or sideways: {layer} may use {sorted(ALLOWED[layer])})")
            elif layer == "methods" and to_layer == "methods" and method is not None and to_method != method:
                wrong.append(f"{where} (sideways between methods, or up to the dispatch beside them)")
    assert wrong == []


def test_modules_and_functions_are_small():
    long_modules, long_functions = [], []
    for path in [*modules(), *sorted((ROOT / "tools").glob("*.py"))]:
        text = path.read_text()
        if text.count("\n") > MAX_MODULE_LINES:
            long_modules.append(f"{path.relative_to(ROOT)}: {text.count(chr(10))} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                body_start = node.body[0].lineno
                if isinstance(node.body[0], ast.Expr) and isinstance(node.body[0].value, ast.Constant):
                    body_start = node.body[0].end_lineno + 1  # the docstring is not code
                length = node.end_lineno - body_start + 1
                if length > MAX_FUNCTION_LINES:
                    long_functions.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}: {length} lines")
    assert long_modules == []
    assert long_functions == []


def test_tools_hold_no_numpy_arithmetic():
    """A tool parses options and calls the library: numpy there means library logic in the wrong house."""
    found = []
    for path in sorted((ROOT / "tools").glob("*.py")):
        for line, target, _ in imports_of(path):
            if target.split(".")[0] in ("numpy", "scipy", "skimage"):
                found.append(f"{path.relative_to(ROOT)}:{line} imports {target}")
    assert found == []


def test_every_public_function_of_a_method_cites_its_paper():
    """numpydoc docstrings with a References section (paper, section, equation) on every public name."""
    missing = []
    for path in sorted((ROOT / "strokefmt" / "methods").rglob("*.py")):
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
                if "References\n" not in (ast.get_docstring(node) or ""):
                    missing.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}")
    assert missing == []


def test_one_test_file_per_tool():
    """Each tool has tests/test_<tool>.py (the shared behaviour is tested over every tool in test_tools_common)."""
    tools = {p.stem for p in (ROOT / "tools").glob("*.py") if not p.name.startswith("_")}
    assert {t for t in tools if not (ROOT / "tests" / f"test_{t}.py").exists()} == set()


#: The tools that work in pipes, and the libraries none of them may load on import (each costs tens to hundreds
#: of milliseconds of start-up, paid by every tool in a pipe).
PLUMBING = ("cat", "sort", "noise", "lerp", "xform", "grid", "info", "select", "map")
HEAVY = ("scipy", "skimage", "OpenImageIO", "skia", "av", "dask", "numba", "sklearn", "PIL")


def test_importing_a_plumbing_tool_loads_no_heavy_library():
    import subprocess
    import sys

    def loaded(extra: str = "") -> str:
        probe = ("import sys, importlib\n"
                 f"for tool in {PLUMBING!r}:\n"
                 "    importlib.import_module('strokefmt_tools.' + tool)\n"
                 f"{extra}\n"
                 f"print(sorted(m for m in {HEAVY!r} if m in sys.modules))\n")
        return subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout.strip()
    assert loaded() == "[]"
    assert loaded("import scipy.ndimage") == "['scipy']"  # the probe sees a heavy library when one is loaded


def test_images_go_to_lab_in_one_place():
    # every method's analysis in L*a*b* is strokefmt.imaging.lab's (scikit-image's rgb2lab); stroke colours
    # are the format's (strokefmt.format.colorspace)
    calls = [f"{path.relative_to(ROOT)}" for path in sorted((ROOT / "strokefmt").rglob("*.py"))
             if path.name != "lab.py" and ("rgb2lab" in path.read_text() or "lab2rgb" in path.read_text())]
    assert calls == []


def test_no_function_takes_a_shared_options_instance_or_an_unused_seed():
    import ast
    found = []
    for path in sorted((ROOT / "strokefmt").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.FunctionDef):
                continue
            defaults = node.args.defaults + [d for d in node.args.kw_defaults if d is not None]
            if any(isinstance(d, ast.Call) for d in defaults):  # one instance shared by every call
                found.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}: a default built once")
            names = {a.arg for a in node.args.args + node.args.kwonlyargs}
            if "seed" in names and not any(isinstance(n, ast.Name) and n.id == "seed" for n in ast.walk(node)):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}: a seed it never uses")
    assert found == []


def test_tools_only_parse_and_call():
    # the command line the tools share is strokefmt/cli; a tool is its options and a call of the library
    sizes = {p.name: len(p.read_text().splitlines()) for p in sorted((ROOT / "tools").glob("*.py"))}
    assert {name: n for name, n in sizes.items() if n > 120} == {}
    assert sum(sizes.values()) < 1600


def test_module_names_say_which_module():
    # one name, one module; a method folder's painter.py (its paint) and options.py (its options) are the layout
    # every method folder shares, named by their folder
    names = {}
    for path in sorted((ROOT / "strokefmt").rglob("*.py")):
        in_method = path.parent.parent.name == "methods"
        if path.name != "__init__.py" and not (in_method and path.name in ("painter.py", "options.py")):
            names.setdefault(path.name, []).append(str(path.relative_to(ROOT)))
    assert {name: paths for name, paths in names.items() if len(paths) > 1} == {}


#: What a flat PNG render needs none of (issue 37: xml.sax.saxutils, for the .ora writer, brought urllib.request
#: and http.client, 65 ms, into every render; tempfile, shutil, fractions and zipfile another 15 ms).
NOT_FOR_A_PNG = (*HEAVY, "urllib.request", "http.client", "xml.sax.saxutils", "tempfile", "shutil", "fractions",
                 "zipfile")


def test_a_flat_png_render_loads_only_what_it_uses(tmp_path):
    import subprocess
    import sys

    from strokefmt import encode
    from strokefmt.ops.grid import grid

    p = grid(64, 48, 8, shape="rect")
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    probe = ("import sys\n"
             "from strokefmt_tools.render import main\n"
             "main(['p.strokes', '-o', 'p.png'], standalone_mode=False)\n"
             f"print(sorted(m for m in {NOT_FOR_A_PNG!r} if m in sys.modules))\n")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True, cwd=tmp_path)
    assert out.stdout.strip() == "[]"
    assert (tmp_path / "p.png").stat().st_size > 0
