"""Measurements (not tests): run with `enneper-sym bench`."""
