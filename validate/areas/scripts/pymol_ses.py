# PyMOL as an external peer for the solvent excluded surface (run by validate/areas/pymol_peer.cpp
# with Debian's python3 and its pymol module; arguments: atoms.pdb radii.txt probe quality).
# The atoms' radii are set from radii.txt (one per line, in file order) so PyMOL sees the
# same spheres as Ocular. Prints one JSON line:
#  - "mesh_area_A2": the area of PyMOL's SES mesh (`show surface` with surface_solvent 0,
#    solvent_radius = probe, surface_quality = quality), exported with get_mtl_obj and summed
#    over its triangles; "mesh_time_s": the surface computation + export (what a user waits);
#  - "dots_area_A2": `get_area` with dot_solvent 0 (PyMOL's dot area; with dot_solvent off it
#    measures the van der Waals surface, not the SES), "dots_time_s".
import json
import math
import sys
import time

from pymol import cmd

pdb, radii_path, probe, quality = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
radii = [float(x) for x in open(radii_path).read().split()]
cmd.feedback("disable", "all", "everything")
cmd.set("retain_order", 1)  # atom index = file order
cmd.load(pdb, "m")
if cmd.count_atoms("m") != len(radii):
    print(json.dumps({"error": "PyMOL read %d atoms, expected %d" % (cmd.count_atoms("m"), len(radii))}))
    sys.exit(3)
cmd.alter("m", "vdw = radii[index - 1]", space={"radii": radii})
cmd.rebuild()
cmd.set("solvent_radius", probe)
cmd.set("surface_solvent", 0)
cmd.set("surface_quality", quality)
cmd.set("dot_solvent", 0)

t0 = time.perf_counter()
cmd.hide("everything")
cmd.show("surface", "m")
mtl, obj = cmd.get_mtl_obj()
mesh_time = time.perf_counter() - t0

v = []
area = 0.0
triangles = 0
for line in obj.splitlines():
    if line.startswith("v "):
        x = line.split()
        v.append((float(x[1]), float(x[2]), float(x[3])))
    elif line.startswith("f "):
        idx = [int(w.split("/")[0]) - 1 for w in line.split()[1:]]
        a = v[idx[0]]
        for k in range(1, len(idx) - 1):
            b, c = v[idx[k]], v[idx[k + 1]]
            ux, uy, uz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
            wx, wy, wz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
            area += 0.5 * math.sqrt((uy * wz - uz * wy) ** 2 + (uz * wx - ux * wz) ** 2 + (ux * wy - uy * wx) ** 2)
            triangles += 1

t0 = time.perf_counter()
dots = cmd.get_area("m")
dots_time = time.perf_counter() - t0
print(json.dumps({"mesh_area_A2": area, "mesh_triangles": triangles, "mesh_time_s": mesh_time,
                  "dots_area_A2": dots, "dots_time_s": dots_time, "quality": quality, "probe_A": probe,
                  "pymol_version": cmd.get_version()[0]}))
