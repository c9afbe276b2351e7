"""Kernels and the claims ledger emitted by `enneper-sym regenerate`. Do not edit."""
