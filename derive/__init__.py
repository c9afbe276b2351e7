"""SymPy derivations: the source of truth for every emitted kernel and ledger row.

Installed as ``enneper_sym.derive``. Never imports the runtime.
"""
