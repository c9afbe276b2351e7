"""The integrator modules `enneper-sym regenerate` emits: the template bound to each system.

Every compiled loop lives once, in ``enneper_sym/integrators/template.py`` (bound there to
a toy system and tested as it is). For each system below the generator writes
``generated/integrators/<name>.py``: the template with its marked system binding replaced by
the system's and the compiled helpers it draws on (``_core``) inlined, so that the only
cross-file call of an emitted loop is the system's right-hand side (the methods' tableaus
are records passed in). Its header hashes
every source its bytes or its machine code depend on: template, core, tableaus (their
record types), and the
right-hand side's modules, followed transitively through their ``enneper_sym`` imports (with
generated kernel modules taken as this run emits them). Source files are read as text:
nothing of the runtime is imported here.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

from .codegen import source_hash
from .sources import closure, layout

TEMPLATE = "enneper_sym/integrators/template.py"
LIBRARY = ("enneper_sym/integrators/_core.py",)
TABLEAUS = "enneper_sym/integrators/_tableaus.py"  # the methods: data the loops are passed
IMPORTS = "import math\nfrom collections import namedtuple\n\nimport numba\nimport numpy as np\n"
PACKAGE_INIT = ('"""Integrator modules emitted by `enneper-sym regenerate` from '
                'enneper_sym/integrators/template.py, one per system. Do not edit."""\n')


@dataclass(frozen=True)
class System:
    """A system the loops are emitted for: its binding (``N_STATE`` and ``rhs``)."""

    title: str
    binding: str


SYSTEMS = {
    "pendulum": System(
        "The Bonnet pendulum with the effects a scene calls for (enneper_sym.equation)",
        "from enneper_sym.equation import N_STATE, rhs"),
    "mathieu": System(
        "The forced Mathieu equation of the small-angle drive (derive/mathieu.py)",
        "from enneper_sym.generated.mathieu import MATHIEU_SYSTEM_SIZE as N_STATE\n"
        "from enneper_sym.generated.mathieu import mathieu_system as rhs"),
    "mathieu_variational": System(
        "The variational (fundamental-matrix) system of the Mathieu equation, for its "
        "Floquet monodromy (derive/mathieu.py)",
        "from enneper_sym.generated.mathieu import MATHIEU_VARIATIONAL_SIZE as N_STATE\n"
        "from enneper_sym.generated.mathieu import mathieu_variational as rhs"),
}


def _body(text: str) -> str:
    """A module's source after its docstring and imports (to inline it)."""
    tree = ast.parse(text)
    start = next(node.lineno for node in tree.body
                 if not isinstance(node, (ast.Import, ast.ImportFrom))
                 and not (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)))
    return "".join(text.splitlines(True)[start - 1:]).strip("\n") + "\n"


def _block(text: str, marker: str) -> tuple[str, str, str]:
    """(before, inside, after) the lines `# >>> marker` ... `# <<< marker`."""
    head, rest = text.split(f"# >>> {marker}", 1)
    inside, tail = rest.split(f"# <<< {marker}", 1)
    return head, inside, tail.split("\n", 1)[1]


def module_source(name: str, root: Path, emitted: dict[str, str]) -> str:
    """The emitted integrator module of system ``name``."""
    system = SYSTEMS[name]
    trees = layout(root)
    read = {label: (trees["enneper_sym"] / label.removeprefix("enneper_sym/")).read_text()
            for label in (TEMPLATE, *LIBRARY, TABLEAUS)}
    _, _, rest = _block(read[TEMPLATE], "library")
    _, _, body = _block(rest, "system")
    sources = {**read, **closure(system.binding, root, emitted)}
    digest = source_hash(*(label + "\n" + sources[label] for label in sorted(sources)))
    doc = [f'"""{system.title}: the compiled integrator loops.', "",
           "GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.",
           f"Template: {TEMPLATE}, inlining {', '.join(LIBRARY)}; see the template for the "
           "methods.",
           f"Sources sha256: {digest} ({', '.join(sorted(sources))})", '"""', ""]
    parts = ["\n".join(doc), IMPORTS, f"# system binding ({name})\n{system.binding}\n"]
    parts += [f"# ---- inlined from {label}\n{_body(read[label])}" for label in LIBRARY]
    parts.append(f"# ---- the template's loops\n{body.strip(chr(10))}\n")
    return "\n\n".join(parts)


def emit(root: Path, emitted: dict[str, str]) -> dict[str, str]:
    """{path under generated/: text} of every integrator module and its package init."""
    files = {f"integrators/{name}.py": module_source(name, root, emitted) for name in SYSTEMS}
    files["integrators/__init__.py"] = PACKAGE_INIT
    return files
