"""The boundary triangles of a geometry's named physical surfaces, for pictures of it: gmsh
meshes the surfaces only (a fraction of the volume's time) and writes its version 2 format
(one line per element, with its physical group), so that no mesh reader beyond the standard
library is needed.
"""
import os
import subprocess
import tempfile


def surface_mesh(geo, gmsh_args):
    """Vertices {tag: (x, y, z)} and {group name: [triangle's vertex tags]} of `geo`."""
    with tempfile.TemporaryDirectory() as scratch:
        msh = os.path.join(scratch, "surfaces.msh")
        subprocess.run(["gmsh", "-2", geo, "-format", "msh2", "-o", msh, *gmsh_args], check=True,
                       stdout=subprocess.DEVNULL)
        with open(msh) as f:
            lines = f.read().split("\n")
    names, vertices, triangles = {}, {}, {}
    i = 0
    while i < len(lines):
        if lines[i] == "$PhysicalNames":
            for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
                dim, tag, name = line.split(maxsplit=2)
                if dim == "2":
                    names[int(tag)] = name.strip('"')
        elif lines[i] == "$Nodes":
            for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
                tag, x, y, z = line.split()
                vertices[int(tag)] = (float(x), float(y), float(z))
        elif lines[i] == "$Elements":
            for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
                fields = [int(v) for v in line.split()]
                if fields[1] == 2 and fields[3] in names:  # a triangle: type 2, then its physical tag
                    triangles.setdefault(names[fields[3]], []).append(fields[3 + fields[2]:])
        i += 1
    return vertices, triangles
