#!/usr/bin/env python3
"""Regenerates the structure seeds of corpus/fuzz_pdb and corpus/fuzz_mmcif from the
structure files of the repository (scenes/structures/) and /work/shared/data/structures/,
trimmed so that each seed stays small (a few kB): a sample of the header records, the
first atoms of the coordinate section, a few HETATM lines (ligands, waters) and the end
records; for mmCIF the categories a reader needs, loops cut to their first rows.
Usage: python3 tests/fuzz/make_seeds.py [more structure files...]"""
import gzip, os, re, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SOURCES = [os.path.join(ROOT, "scenes", "structures"), "/work/shared/data/structures"]


def read(path):
    data = open(path, "rb").read()
    if data[:2] == b"\x1f\x8b":
        data = gzip.decompress(data)
    elif data[:2] == b"\x1f\x9d":
        data = subprocess.run(["gzip", "-dc"], input=data, stdout=subprocess.PIPE, check=True).stdout
    return data.decode("latin-1")


def trim_pdb(text):
    lines = text.splitlines()
    out, per_record = [], {}
    first_atom = next((i for i, l in enumerate(lines) if l[:6] in ("ATOM  ", "HETATM", "MODEL ")), len(lines))
    for l in lines[:first_atom]:  # at most 3 lines of each header record type, 60 in all
        rec = l[:6]
        if per_record.get(rec, 0) < 3 and len(out) < 60:
            per_record[rec] = per_record.get(rec, 0) + 1
            out.append(l)
    coords = [l for l in lines[first_atom:] if l[:6] in ("ATOM  ", "HETATM", "TER   ", "ANISOU", "MODEL ", "ENDMDL")]
    head = coords[:120]
    hets = [l for l in coords[120:] if l.startswith("HETATM")][:20]
    out += head
    if hets:
        out += ["TER"] + hets
    out += [l for l in lines if l.startswith("CONECT")][:8]
    out += [l for l in lines if l.startswith("MASTER")][:1]
    out.append("END")
    return "\n".join(out) + "\n"


KEEP_CIF = {"_entry", "_cell", "_symmetry", "_exptl", "_entity", "_entity_poly_seq", "_struct_asym",
            "_chem_comp", "_atom_type", "_atom_sites", "_atom_site", "_struct_conn", "_struct_conf",
            "_struct_sheet_range", "_pdbx_struct_oper_list", "_pdbx_nonpoly_scheme",
            "_pdbx_struct_assembly", "_pdbx_poly_seq_scheme", "_pdbx_database_status"}


def trim_cif(text):
    """The categories of KEEP_CIF (PDB mmCIF files separate categories with '#' lines),
    loops cut to 6 rows (_atom_site: 100 rows, and a few HETATM rows from its end)."""
    lines = text.splitlines()
    sections, cur = [], []
    for l in lines:
        cur.append(l)
        if l.strip() == "#":
            sections.append(cur)
            cur = []
    sections.append(cur)
    out = []
    for sec in sections:
        tags = [l for l in sec if l.startswith("_")]
        cat = tags[0].split(".")[0] if tags else ""
        if sec and sec[0].startswith("data_"):
            out += sec[:1]
            sec = sec[1:]
            if not tags:
                out += sec
                continue
        if not tags:
            continue
        if cat not in KEEP_CIF:
            continue
        if not any(l.strip() == "loop_" for l in sec):
            out += sec
            continue
        head = [l for l in sec if l.strip() == "loop_" or l.startswith("_")]
        rows, in_text, row = [], False, []
        for l in sec[len(head):]:
            if l.strip() == "#" and not in_text:
                break
            row.append(l)
            if l.startswith(";"):
                in_text = not in_text
            if not in_text:
                rows.append(row)
                row = []
        if cat == "_atom_site":
            keep = rows[:100] + [r for r in rows[100:] if r[0].startswith("HETATM")][:12]
        else:
            keep = rows[:6]
        out += head + [l for r in keep for l in r] + ["#"]
    return "\n".join(out) + "\n"


def main():
    files = []
    for d in SOURCES:
        if os.path.isdir(d):
            files += [os.path.join(d, f) for f in sorted(os.listdir(d))]
    files += sys.argv[1:]
    done = set()
    for path in files:
        base = os.path.basename(path)
        stem = re.sub(r"(\.gz|\.Z)$", "", base)
        if stem in done or base.endswith(".md"):
            continue
        text = read(path)
        if text.lstrip().lower().startswith("data_"):
            target, seed = "fuzz_mmcif", trim_cif(text)
        else:
            target, seed = "fuzz_pdb", trim_pdb(text)
        done.add(stem)
        out = os.path.join(HERE, "corpus", target, stem)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        with open(out, "w", encoding="latin-1") as f:
            f.write(seed)
        print(f"{out}: {len(seed)} bytes, {seed.count(chr(10))} lines")


if __name__ == "__main__":
    main()
