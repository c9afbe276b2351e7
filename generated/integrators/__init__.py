"""Integrator modules emitted by `enneper-sym regenerate` from enneper_sym/integrators/template.py, one per system. Do not edit."""
