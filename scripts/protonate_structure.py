#!/usr/bin/env python3
"""Adds hydrogens to a structure with PyMOL (Debian's python3-pymol) and writes PDB.

Usage: /usr/bin/python3 scripts/protonate_structure.py IN OUT
Removes waters first (PyMOL's 'solvent' selection), then cmd.h_add on everything. The
protonated copies of the test structures (scenes/structures/*_h.pdb) were written with it.
"""
import sys

from pymol import cmd


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: protonate_structure.py IN OUT")
    src, dst = sys.argv[1], sys.argv[2]
    cmd.load(src, "m")
    cmd.remove("solvent")
    cmd.h_add("all")
    cmd.save(dst, "m")


if __name__ == "__main__":
    main()
