"""The native aortic root's leaflets in 3D as built (benchmarks/geometry/native_valve_3d.geo):
the boundary triangles of the groups leaflet_1..3 and the closing disc, drawn with matplotlib
(gmsh_surfaces.py reads them).

    /usr/bin/python3 benchmarks/charts/native_root_3d.py out.png [-setnumber h 0.006 ...]
"""
import os
import sys

sys.dont_write_bytecode = True  # the source tree may be read-only
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gmsh_surfaces  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

GEO = os.path.join(os.path.dirname(__file__), "..", "geometry", "native_valve_3d.geo")
COLOURS = {"leaflet_1": "#c0392b", "leaflet_2": "#2e86c1", "leaflet_3": "#28b463", "closing": "#bbbbbb"}


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: native_root_3d.py out.png [gmsh options, e.g. -setnumber h_leaflet 0.001]")
    vertices, triangles = gmsh_surfaces.surface_mesh(GEO, sys.argv[2:])
    fig = plt.figure(figsize=(10, 5))
    for panel, (elevation, azimuth, title) in enumerate([(25, -60, "side"), (90, -90, "from the aorta (+z)")]):
        ax = fig.add_subplot(1, 2, panel + 1, projection="3d")
        for group, colour in COLOURS.items():
            faces = [[tuple(1e3 * c for c in vertices[v]) for v in t] for t in triangles.get(group, [])]
            ax.add_collection3d(Poly3DCollection(faces, facecolor=colour, edgecolor="k", linewidth=0.1,
                                                 alpha=0.35 if group == "closing" else 0.9))
        ax.set_xlim(-24, 24), ax.set_ylim(-24, 24), ax.set_zlim(-4, 24)
        ax.set_box_aspect((48, 48, 28))
        ax.view_init(elev=elevation, azim=azimuth)
        ax.set_xlabel("x [mm]"), ax.set_ylabel("y [mm]"), ax.set_zlabel("z [mm]")
        ax.set_title(title)
    fig.suptitle("Native aortic root (Table 1): leaflets 1-3 and the closing disc, open position")
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=130)


if __name__ == "__main__":
    main()
