#!/usr/bin/python3
"""Render a structure and measure its surfaces from Python, then do the same for a
"trajectory" of moved copies, as an MDAnalysis or mdtraj loop would with its frames'
coordinates (universe.atoms.positions, traj.xyz * 10 for nm -> A):

    PYTHONPATH=build/python python3 cli/python/example.py scenes/structures/1ubq.pdb ubq.exr
"""
import sys

import numpy as np

import ocular

path = sys.argv[1] if len(sys.argv) > 1 else "scenes/structures/1ubq.pdb"
out = sys.argv[2] if len(sys.argv) > 2 else "ubq.exr"

s = ocular.load_structure(path)
print(f"{path}: {len(s)} atoms, {int(s.select('protein').sum())} protein, {int(s.select('water').sum())} water")

frame = ocular.render(s, size=(400, 300), spp=8, color="chain", background="transparent")
covered = frame.atom_id >= 0
print(f"rendered {frame.width}x{frame.height}: {covered.mean():.1%} covered, mean AO {frame.ao[covered].mean():.3f}")
frame.save(out)  # EXR + PNG, as `ocular render` writes them

sas = ocular.area(s, surface="sas", per_atom=True)
ses = ocular.area(s, surface="ses")
print(f"SAS {sas['total_area_A2']:.2f} A^2 over {len(sas['atoms'])} atoms; "
      f"SES {ses['total_area_A2']:.2f} A^2, volume {ses['volume_A3']:.1f} A^3")

# Per-frame analysis: the same atoms, other coordinates.
rng = np.random.default_rng(0)
for k in range(3):
    xyz = s.positions + rng.normal(scale=0.1, size=s.positions.shape)  # a thermal jiggle
    print(f"frame {k}: SAS {ocular.area(s.with_positions(xyz))['total_area_A2']:.2f} A^2")
