"""Figures of the plate."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import geometry

# The paper's plate (Methods): c = 0.7, R = 12 cm; drawn out to r = R.
PAPER_C, PAPER_R = 0.7, 0.12


def plate_at_angles(path: Path, angles_over_pi, *, c=PAPER_C, R=PAPER_R, r_edge=PAPER_R,
                    order=1, edge_phi=0.0) -> Path:
    """The constrained plate at several Bonnet angles, with one edge point's path."""
    from .output import figure, staged_file

    r, phi = np.meshgrid(np.linspace(0, r_edge, 25), np.linspace(0, 2 * np.pi, 73))
    cycle = np.linspace(0, 2 * np.pi, 361)
    path_points = geometry.surface(r_edge, edge_phi, cycle, c, R, order=order)
    fig = figure(figsize=(3.2 * len(angles_over_pi), 3.4))
    for i, a in enumerate(angles_over_pi):
        theta = a * np.pi
        xyz = geometry.surface(r, phi, theta, c, R, order=order)
        ax = fig.add_subplot(1, len(angles_over_pi), i + 1, projection="3d")
        ax.plot_surface(*(100 * xyz[..., k] for k in range(3)), cmap="viridis",
                        linewidth=0, antialiased=True, alpha=0.9)
        ax.plot(*(100 * path_points[:, k] for k in range(3)), color="red", lw=1)
        point = geometry.surface(r_edge, edge_phi, theta, c, R, order=order)
        ax.scatter(*(100 * point[k] for k in range(3)), color="red", s=12)
        ax.set_title(f"theta = {a:g} pi")
        ax.set_box_aspect((1, 1, 0.5))
        ax.set_axis_off()
    fig.suptitle("Enneper plate under the constrained Bonnet motion (red: an edge point's path)")
    path = Path(path)
    with staged_file(path) as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight")
    return path


def mode_shape(spectrum, index: int, path: Path | None = None, *, amplitude: float = 0.15):
    """One normal mode: the equilibrium displaced along the mode (largest displacement
    ``amplitude`` r_edge), coloured by the normal displacement, and its top view. Saved to
    ``path`` if given; returned as a figure (outside pyplot: a notebook shows it inline, a
    headless run needs no backend)."""
    from .output import figure

    shell, mode = spectrum.shell, spectrum.modes[index]
    x = spectrum.statics.x
    scale = amplitude * shell.mesh.r_edge / np.abs(mode.shape).max()
    moved = 100 * (x + scale * mode.shape)
    w = (mode.shape * shell.rest_normals()).sum(1)
    fig = figure(figsize=(8.4, 3.8))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.plot_trisurf(moved[:, 0], moved[:, 1], moved[:, 2], triangles=shell.mesh.faces,
                    cmap="coolwarm", linewidth=0, antialiased=True, alpha=0.95)
    ax.set_box_aspect((1, 1, 0.5))
    ax.set_axis_off()
    ax2 = fig.add_subplot(1, 2, 2)
    top = ax2.tripcolor(100 * x[:, 0], 100 * x[:, 1], shell.mesh.faces, w, cmap="coolwarm",
                        shading="gouraud")
    ax2.set_aspect("equal")
    ax2.set_xlabel("x (cm)")
    ax2.set_ylabel("y (cm)")
    fig.colorbar(top, ax=ax2, label="normal displacement (mode units)")
    fig.suptitle(f"mode {index + 1}: {mode.frequency:.3f} Hz, {mode.label} (Bonnet overlap "
                 f"{mode.bonnet_overlap:.3f})")
    if path is not None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=100, bbox_inches="tight")
    return fig
