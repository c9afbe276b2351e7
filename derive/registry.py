"""Every derivation that `enneper-sym regenerate` runs, in ledger order.

Each entry: output module name -> (derivation module, keyword arguments of its derive()).
The derivation module's source is hashed into the header of what it emits.
"""

DERIVATIONS = {
    "geometry_n1": ("geometry", {"order": 1}),
    "geometry_n2": ("geometry", {"order": 2}),
    "magnet": ("magnet", {}),
    "magnet_radial": ("magnet", {"moment": "radial"}),
    "mathieu": ("mathieu", {}),
    "energy": ("energy", {}),
    "dynamics": ("dynamics", {}),
    "observables": ("observables", {}),
    "shell": ("shell", {}),
    "figures": ("figures", {}),
}

# The order regenerate starts them in, heaviest first (measured), so that two processes
# finish together: energy after the shell, so that it runs where dynamics has derived the
# geometry it builds on. It does not change the output, which follows DERIVATIONS.
SCHEDULE = ("dynamics", "magnet", "shell", "energy", "mathieu", "magnet_radial", "geometry_n1",
            "geometry_n2", "observables", "figures")
