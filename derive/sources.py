"""Source files of the package as text, and the modules a source reaches by its imports.

The generator hashes what each generated file depends on; it finds those files here without
importing them (derive/ imports nothing of the runtime), in the repository layout (derive/,
generated/, enneper_sym/ side by side) or the installed one (all under enneper_sym/).
"""

from __future__ import annotations

import ast
from pathlib import Path


def layout(root: Path) -> dict[str, Path]:
    """Where the package's source trees are: the repository (editable) or an install."""
    if (root / "enneper_sym" / "__init__.py").is_file():  # repository: derive/ beside it
        return {"enneper_sym": root / "enneper_sym", "generated": root / "generated",
                "derive": root / "derive"}
    return {"enneper_sym": root, "generated": root / "generated", "derive": root / "derive"}


def repository_path(module: str, root: Path) -> tuple[str, Path | None]:
    """(label as in the repository, file or None) of an ``enneper_sym`` module."""
    trees = layout(root)
    parts = module.split(".")
    if parts[:2] in (["enneper_sym", "generated"], ["enneper_sym", "derive"]):
        label, base, rest = parts[1], trees[parts[1]], parts[2:]
    else:
        label, base, rest = "enneper_sym", trees["enneper_sym"], parts[1:]
    if base.joinpath(*rest, "__init__.py").is_file():
        return "/".join([label, *rest, "__init__.py"]), base.joinpath(*rest, "__init__.py")
    if rest and base.joinpath(*rest[:-1], rest[-1] + ".py").is_file():
        return ("/".join([label, *rest[:-1], rest[-1] + ".py"]),
                base.joinpath(*rest[:-1], rest[-1] + ".py"))
    return "/".join([label, *rest]), None


def imports(text: str, module: str) -> list[str]:
    """The ``enneper_sym`` modules a source imports (absolute or relative), anywhere in it.

    ``module`` is the source's own dotted name (``pkg.__init__`` for a package), which
    anchors its relative imports; ``from m import name`` lists both m and m.name (the
    caller keeps whichever is a module)."""
    package = module.rsplit(".", 1)[0]
    found = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            found.append(base)
            found += [f"{base}.{a.name}" for a in node.names]
    return [m for m in found if m.split(".")[0] == "enneper_sym"]


def closure(text: str, root: Path, emitted: dict[str, str],
            module: str = "enneper_sym._") -> dict[str, str]:
    """{label: text} of every module ``text`` (the source of ``module``) reaches through
    enneper_sym imports, transitively; generated modules as ``emitted`` holds them."""
    seen: dict[str, str] = {}
    todo = imports(text, module)
    while todo:
        module = todo.pop()
        label, path = repository_path(module, root)
        if label in seen:
            continue
        key = label.removeprefix("generated/")
        if label.startswith("generated/") and key in emitted:
            source = emitted[key]
        elif path is not None:
            source = path.read_text()
        else:
            continue  # a name imported from a module (from x import name), not a module
        seen[label] = source
        todo += imports(source, f"{module}.__init__" if label.endswith("__init__.py") else module)
    return seen
