"""enneper-sym: the Bonnet zero mode of Enneper non-Euclidean plates as verified kernels.

Importing the package is cheap: submodules (``geometry``, ...) load their kernels on use.
"""

__version__ = "0.1.0"
