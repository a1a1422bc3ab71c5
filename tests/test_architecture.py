"""The package's floors, checked on the source (ast, every import statement,
including those inside functions and classes): python-flint is sealed inside
the number floor (exactgrasp/algebra and exactgrasp/numbers), and the number
floor imports no geometry (docs/backends.md, "Where python-flint is used")."""
import ast
import pathlib

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "exactgrasp"
NUMBER_FLOOR = ("algebra", "numbers")

#: modules outside the number floor still allowed to import flint, with the
#: reason each one is not yet sealed (empty: every module is sealed).
FLINT_ALLOWED: dict[str, str] = {}

#: what the number floor may import from the package itself
NUMBER_FLOOR_MAY_IMPORT = ("exactgrasp.algebra", "exactgrasp.numbers", "exactgrasp.errors")


def _module_name(path: pathlib.Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def absolute_imports(source: str, module: str, is_package: bool = False):
    """Every module named by an import statement anywhere in ``source``
    (top level, in functions, in classes), resolved to an absolute dotted
    name (relative imports against ``module``), plus string-literal
    arguments of importlib.import_module / __import__ calls."""
    out = set()
    base = module.split(".") if is_package else module.split(".")[:-1]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = base[:len(base) - (node.level - 1)]
                mod = ".".join(anchor + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            out.add(mod)
            out |= {f"{mod}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name in ("import_module", "__import__"):
                out.add(node.args[0].value)
    return out


def _is_flint(name: str) -> bool:
    return name == "flint" or name.startswith("flint.")


def _sources():
    for path in sorted(PACKAGE.rglob("*.py")):
        yield path, _module_name(path), path.read_text()


def _in_number_floor(module: str) -> bool:
    return module.split(".")[1:2] and module.split(".")[1] in NUMBER_FLOOR


def test_the_checker_sees_every_kind_of_import():
    src = ("import os\n"
           "def f():\n    import flint\n    return flint.arb(1)\n"
           "class C:\n    def g(self):\n        from flint import fmpz_poly\n"
           "import importlib\nm = importlib.import_module('flint')\n"
           "from ..numbers.real import to_ball\nfrom . import hull\n")
    got = absolute_imports(src, "exactgrasp.parts.x")
    assert "flint" in got and "flint.fmpz_poly" in got
    assert "exactgrasp.numbers.real.to_ball" in got and "exactgrasp.parts.hull" in got
    assert not any(_is_flint(m) for m in absolute_imports("import flintlock\nfrom os import path\n", "exactgrasp.x"))


def test_flint_is_imported_only_by_the_number_floor():
    offenders = []
    for path, module, src in _sources():
        if _in_number_floor(module) or module in FLINT_ALLOWED:
            continue
        if any(_is_flint(m) for m in absolute_imports(src, module, path.name == "__init__.py")):
            offenders.append(str(path.relative_to(PACKAGE.parent)))
    assert offenders == [], f"python-flint imported outside exactgrasp/algebra and exactgrasp/numbers: {offenders}"


def test_the_allow_list_is_current():
    """Every allowed module exists and still needs its exception."""
    for module in FLINT_ALLOWED:
        path = PACKAGE.parent / (module.replace(".", "/") + ".py")
        assert path.exists(), module
        assert any(_is_flint(m) for m in absolute_imports(path.read_text(), module)), \
            f"{module} no longer imports flint: drop it from FLINT_ALLOWED"


def test_the_number_floor_imports_no_geometry():
    bad = []
    for path, module, src in _sources():
        if not _in_number_floor(module):
            continue
        for m in absolute_imports(src, module, path.name == "__init__.py"):
            if m.startswith("exactgrasp") and not m.startswith(NUMBER_FLOOR_MAY_IMPORT):
                bad.append((module, m))
    assert bad == []



def private_imports(source: str, module: str, is_package: bool = False):
    """(importing module, imported dotted name) for every ``from M import _x``
    of a private name from *another* module of the package (STYLE: private
    helpers are not imported across modules; make them public or move them).
    Importing a public name under a private alias (``import f as _f``) is fine."""
    out = []
    base = module.split(".") if is_package else module.split(".")[:-1]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = base[:len(base) - (node.level - 1)]
                mod = ".".join(anchor + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if not mod.startswith("exactgrasp") or mod == module:
                continue
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    out.append(f"{module} imports {mod}.{a.name}")
    return out


def test_the_private_import_checker_sees_them():
    src = "from .diameter import _sorted, contact_events as _ce\nfrom ..numbers.real import _Prec\n"
    got = private_imports(src, "exactgrasp.mechanics.x")
    assert got == ["exactgrasp.mechanics.x imports exactgrasp.mechanics.diameter._sorted",
                   "exactgrasp.mechanics.x imports exactgrasp.numbers.real._Prec"]


def test_no_private_helper_is_imported_across_modules():
    bad = []
    for path, module, source in _sources():
        bad += private_imports(source, module, path.name == "__init__.py")
    assert not bad, "\n".join(bad)
