#!/usr/bin/env python3
# Writes tests/cli/malformed_inputs.json, the malformed-input corpus that
# malformed_inputs_test.cpp runs (its format is described there). The JSON is committed;
# edit this generator and rerun it to change the corpus:  python3 tests/cli/make_malformed_inputs.py
import os
import json
cases = []
def case(name, args, exit, words, files=None, setup=None):
    c = {"name": name, "args": args, "exit": exit, "words": words}
    if files: c["files"] = files
    if setup: c["setup"] = setup
    cases.append(c)

CRN = "{root}/scenes/structures/1crn.pdb"
def scene(extra, reps=None):
    s = '{"structures": ["%s"]' % CRN
    if reps is not None: s += ', "representations": ' + reps
    return s + extra + '}'
def scene_case(name, text, words, exit=1):
    case("scene/" + name, "render {dir}/s.json -q -o {dir}/o.exr", exit, (["s.json"] if exit else []) + words,
         files={"s.json": text})

# ---------------- scene JSON: syntax ----------------
scene_case("empty-file", "", ["malformed JSON"])
scene_case("whitespace-only", "   \n\t\n", ["malformed JSON"])
scene_case("truncated", '{"structures": ["x.pdb"', ["malformed JSON", ":1:"])
scene_case("trailing-comma", '{"structures": ["x.pdb"],}', ["malformed JSON"])
scene_case("single-quotes", "{'structures': []}", ["malformed JSON"])
scene_case("nan-literal", scene(', "image": {"width": NaN}'), ["malformed JSON"])
scene_case("infinity-literal", scene(', "image": {"width": Infinity}'), ["malformed JSON"])
scene_case("number-overflow", scene(', "lights": [{"intensity": 1e999}]'), ["malformed JSON", "1e999"])
scene_case("duplicate-key", scene(', "image": {"width": 10, "width": 20}'), ["$.image.width", "duplicate key"])
scene_case("top-level-array", "[1, 2, 3]", ["$", "expected an object"])
scene_case("top-level-string", '"scene"', ["$", "expected an object"])
scene_case("binary-nul", {"hex": "7b22737472756374757265223a00"}, ["binary data", "NUL"])
scene_case("invalid-utf8", {"hex": "7b22737472756374757265ff223a205b5d7d"}, ["malformed JSON"])
scene_case("deep-array-70000", {"repeat": "[", "count": 70000, "then": {"repeat": "]", "count": 70000}},
           ["nested deeper than 64"])
scene_case("deep-object-70000", {"repeat": '{"a":', "count": 70000, "then": {"repeat": "}", "count": 70000}},
           ["nested deeper than 64"])
scene_case("deep-wrong-type-value", {"prefix": '{"structures": ["x"], "camera": ', "repeat": "[", "count": 70000,
                                     "then": {"repeat": "]", "count": 70000, "then": {"text": "}"}}},
           ["nested deeper than 64"])
scene_case("deep-65", {"prefix": '{"structures": ', "repeat": "[", "count": 65, "then": {"repeat": "]", "count": 65, "then": {"text": "}"}}},
           ["nested deeper than 64"])
scene_case("huge-unknown-key", {"prefix": '{"structures": ["x.pdb"], "', "repeat": "k", "count": 20000000,
                                "then": {"text": '": 1}'}}, ['$["kkkkkkk', '...', "unknown key"])
scene_case("huge-unknown-value", {"prefix": '{"structures": ["%s"], "representations": [{"type": "' % CRN, "repeat": "x", "count": 10000000,
                                  "then": {"text": '"}]}'}}, ["$.representations[0].type", "unknown representation type", "xxx..."])
scene_case("huge-wrong-type-array", {"prefix": '{"structures": ["%s"], "image": [' % CRN, "repeat": "1,", "count": 1000000,
                                     "then": {"text": '1]}'}}, ["$.image", "an array of 1000001 values"])

# ---------------- scene JSON: schema ----------------
scene_case("no-structures", '{}', ['missing required key "structures"'])
scene_case("structures-empty", '{"structures": []}', ["$.structures", "at least one structure"])
scene_case("structures-number", '{"structures": 5}', ["$.structures", "expected an array"])
case("scene/structure-missing-file", "render {dir}/s.json -q -o {dir}/o.exr", 1, ["{dir}/nope.pdb", "no such file"],
     files={"s.json": '{"structures": ["nope.pdb"]}'})
scene_case("structure-empty-path", '{"structures": [""]}', ["$.structures[0]", "must not be empty"])
scene_case("structure-model-0", '{"structures": [{"path": "%s", "model": 0}]}' % CRN, ["$.structures[0].model"])
case("scene/structure-model-9", "render {dir}/s.json -q -o {dir}/o.exr", 1, ["1crn.pdb", "model 9 requested"],
     files={"s.json": '{"structures": [{"path": "%s", "model": 9}]}' % CRN})
scene_case("structure-unknown-key", '{"structures": [{"path": "%s", "modle": 1}]}' % CRN, ["modle", 'did you mean "model"'])
scene_case("typo-top-key", scene(', "representation": []'), ["$.representation", 'did you mean "representations"'])
scene_case("unknown-top-key", scene(', "zzz": 1'), ["$.zzz", "unknown key"])
scene_case("reps-empty", scene('', '[]'), ["$.representations", "at least one representation"])
scene_case("reps-object", scene('', '{}'), ["$.representations", "expected an array"])
scene_case("rep-no-type", scene('', '[{}]'), ['missing required key "type"'])
scene_case("rep-bad-type", scene('', '[{"type": "spacefil"}]'), ["$.representations[0].type", 'did you mean "spacefill"'])
scene_case("rep-structure-index", scene('', '[{"type": "spacefill", "structure": 3}]'), ["$.representations[0].structure", "no structure 3"])
scene_case("rep-structure-negative", scene('', '[{"type": "spacefill", "structure": -1}]'), ["$.representations[0].structure"])
for key, val, words in [
    ("radius_scale", "0", ["must be in (0, 10]"]), ("radius_scale", "1e300", ["must be in (0, 10]"]),
    ("radius_scale", "-1", ["must be in"]), ("radius_scale", '"1"', ["expected a number"]),
    ("probe_radius_A", "-0.1", ["must be between 0 and"]), ("probe_radius_A", "1e300", ["must be between 0 and"]),
    ("probe_radius_A", "true", ["expected a number"]),
    ("stick_radius_A", "1e30", ["must be in (0, 10] A"]), ("stick_radius_A", "0", ["must be in (0, 10] A"]),
    ("ball_scale", "1e9", ["must be in (0, 10]"]),
    ("isovalue", "1e6", ["must be at most 100"]), ("isovalue", "null", ["expected a number"]),
    ("grid_spacing_A", "1e300", ["must be in (0, 10] A"]), ("grid_spacing_A", "0", ["must be in (0, 10] A"]),
    ("cutoff_sigmas", "1", ["must be in [2, 10]"]), ("cutoff_sigmas", "11", ["must be in [2, 10]"]),
    ("selection", '""', ["must not be empty"]), ("selection", "5", ["expected a string"]),
    ("selection", '"(protein"', ["$.representations[0].selection", "expected ')'"]),
    ("selection", '"resname"', ["$.representations[0].selection", "resname"]),
    ("selection", '"protein andd water"', ["$.representations[0].selection", "andd"]),
    ("selection", '"resid 10-5"', ["$.representations[0].selection", "empty range"]),
    ("selection", '"element Qq"', ["$.representations[0].selection", "Qq"]),
    ("selection", '"not"', ["$.representations[0].selection"]),
    ("selection", '"protein or"', ["$.representations[0].selection"]),
    ("selection", '")"', ["$.representations[0].selection", "found ')'"]),
    ("color", '"#12345"', ["$.representations[0].color"]), ("color", '"#gggggg"', ["$.representations[0].color"]),
    ("color", '"rainbow"', ["$.representations[0].color", "unknown color scheme"]),
    ("color", '{"scheme": "uniform", "low": "#000000"}', ["$.representations[0].color.low", "bfactor"]),
    ("color", '{"scheme": "bfactor", "min": 5, "max": 1}', ["$.representations[0].color.max", "greater than"]),
    ("color", '7', ["$.representations[0].color"]),
    ("radii", '""', ["$.representations[0].radii", "must not be empty"]),
]:
    scene_case("rep-%s-%s" % (key, "".join(ch for ch in val if ch.isalnum())[:12] or "x"),
               scene('', '[{"type": "spacefill", "%s": %s}]' % (key, val)), words)
scene_case("rep-selection-deep-parens", scene('', '[{"type": "spacefill", "selection": "%s"}]' % ("(" * 600 + "all" + ")" * 600)),
           ["$.representations[0].selection", "nested too deeply"])
scene_case("rep-selection-too-long", scene('', '[{"type": "spacefill", "selection": "%s"}]' % (" or ".join(["all"] * 12000))),
           ["$.representations[0].selection", "too long"])
scene_case("rep-selection-selects-nothing", scene('', '[{"type": "spacefill", "selection": "none"}]'),
           ["s.json", "nothing to render"])
for key, val, words in [
    ("fov_deg", "1e-300", ["$.camera.fov_deg", "must be in [0.01, 179] degrees"]),
    ("fov_deg", "180", ["$.camera.fov_deg"]), ("fov_deg", "0", ["$.camera.fov_deg"]),
    ("margin", "1e300", ["$.camera.margin", "must be in [0.01, 100]"]), ("margin", "0", ["$.camera.margin"]),
    ("ortho_height_A", "-5", ["$.camera.ortho_height_A"]),
    ("projection", '"fisheye"', ["$.camera.projection", "unknown projection"]),
    ("view_direction", "[0, 0, 0]", ["$.camera.view_direction", "zero vector"]),
    ("view_direction", "[1, 2]", ["$.camera.view_direction", "array of 3 numbers"]),
    ("view_direction", "[0, 1, 0]", ["$.camera", "the default \"up\"", "parallel"]),
    ("up", "[0, 0, 1e308]", ["$.camera.up", "parallel"]),
    ("frame_selection", '"protein and ("', ["$.camera.frame_selection"]),
    ("auto_frame", '"yes"', ["$.camera.auto_frame", "expected true or false"]),
]:
    scene_case("camera-%s-%s" % (key, "".join(ch for ch in val if ch.isalnum())[:10] or "x"),
               scene(', "camera": {"%s": %s}' % (key, val)), words)
scene_case("camera-view-dir-huge-not-parallel", scene(', "camera": {"view_direction": [1e308, 0, 0], "up": [0, 1e308, 0]}'),
           [], exit=0)
scene_case("camera-eye-equals-target", scene(', "camera": {"auto_frame": false, "eye": [1, 2, 3], "target": [1, 2, 3]}'),
           ["$.camera.eye", "same point"])
scene_case("camera-eye-far", scene(', "camera": {"auto_frame": false, "eye": [1e300, 0, 0], "target": [0, 0, 0]}'),
           ["$.camera.eye[0]", "within"])
scene_case("camera-eye-with-autoframe", scene(', "camera": {"auto_frame": true, "eye": [0, 0, 50]}'),
           ["$.camera.eye", "not used when"])
for key, val, words in [
    ("intensity", "1e308", ["$.lights[0].intensity", "must be in [0, 1000]"]),
    ("intensity", "-1", ["$.lights[0].intensity"]),
    ("direction", "[0, 0, 0]", ["$.lights[0].direction", "zero vector"]),
    ("space", '"screen"', ["$.lights[0].space", "unknown light space"]),
    ("color", '"reddish"', ["$.lights[0].color", "unknown color"]),
]:
    scene_case("light-%s-%s" % (key, "".join(ch for ch in val if ch.isalnum())[:10] or "x"),
               scene(', "lights": [{"%s": %s}]' % (key, val)), words)
scene_case("light-direction-huge", scene(', "lights": [{"direction": [1e308, 1e308, 1e308]}], "image": {"width": 16, "height": 16}'),
           [], exit=0)
scene_case("lights-object", scene(', "lights": {"direction": [1, 1, 1]}'), ["$.lights", "expected an array"])
for key, val in [("ambient", "-1"), ("diffuse", "1e300"), ("specular", "101"), ("shininess", "1e9")]:
    scene_case("material-%s" % key, scene(', "material": {"%s": %s}' % (key, val)), ["$.material." + key, "must be in"])
for key, val, words in [
    ("width", "0", ["$.image.width", "1..16384"]), ("width", "16385", ["$.image.width"]),
    ("width", "4294967360", ["$.image.width"]), ("height", "1.5", ["$.image.height", "integer"]),
    ("height", "-48", ["$.image.height"]), ("background", '"#fff"', ["$.image.background"]),
]:
    scene_case("image-%s-%s" % (key, "".join(ch for ch in val if ch.isalnum())[:10]),
               scene(', "image": {"%s": %s}' % (key, val)), words)
scene_case("image-16384-squared-memory", scene(', "image": {"width": 16384, "height": 16384}'),
           ["16384x16384", "would need about", "--max-memory"])
for key, val, words in [
    ("method", '"raytrace"', ["$.ao.method", "unknown AO method"]),
    ("volume_resolution", "1024", ["$.ao.volume_resolution", "1..512"]),
    ("ssao_blur_px", "64", ["$.ao.ssao_blur_px", "0..32"]),
    ("ssao_samples", "0", ["$.ao.ssao_samples"]), ("ssao_radius_A", "0", ["$.ao.ssao_radius_A"]),
    ("max_distance_A", "-1", ["$.ao.max_distance_A"]), ("max_distance_A", "1e300", ["$.ao.max_distance_A"]),
    ("density_scale_g", "1e300", ["$.ao.density_scale_g"]), ("darkening_sigma_px", "0", ["$.ao.darkening_sigma_px"]),
    ("darkening_strength", "-2", ["$.ao.darkening_strength"]),
]:
    scene_case("ao-%s-%s" % (key, "".join(ch for ch in val if ch.isalnum())[:10]),
               scene(', "ao": {"%s": %s}' % (key, val)), words)
for key, val, words in [
    ("spp", "0", ["$.render.spp"]), ("spp", "1e30", ["$.render.spp"]),
    ("seed", "-1", ["$.render.seed", ">= 0"]), ("seed", "1e30", ["$.render.seed"]),
    ("seed", "18446744073709551616", ["$.render.seed"]), ("seed", '"7"', ["$.render.seed"]),
    ("target_error", "-0.1", ["$.render.target_error"]), ("time_budget_s", "-1", ["$.render.time_budget_s"]),
    ("ao_rays_per_sample", "5000", ["$.render.ao_rays_per_sample"]),
]:
    scene_case("render-%s-%s" % (key, "".join(ch for ch in val if ch.isalnum())[:10]),
               scene(', "render": {"%s": %s}' % (key, val)), words)
scene_case("aovs-unknown", scene(', "aovs": ["Z", "depth"]'), ["$.aovs[1]", "unknown AOV"])
scene_case("aovs-twice", scene(', "aovs": ["Z", "Z"]'), ["$.aovs[1]", "listed twice"])
scene_case("validate-ray-method", scene(', "validate": {"ao_methods": ["ray"]}'), ["$.validate.ao_methods[0]"])
scene_case("validate-bound-inverted", scene(', "validate": {"expect": {"all": {"coverage_iou": {"min": 1, "max": 0}}}}'),
           ["$.validate.expect.all.coverage_iou.max"])
scene_case("scene-is-folder", "x", ["is a folder"], exit=1)
cases[-1]["args"] = "render {dir} -q -o {dir}/o.exr"; cases[-1]["words"] = ["is a folder"]; del cases[-1]["files"]
cases[-1]["args"] = "render {dir}/sub.json -q -o {dir}/o.exr"; cases[-1]["setup"] = "mkdir {dir}/sub.json"

# ---------------- render command line ----------------
def cli(name, args, exit, words, **kw):
    case("render-cli/" + name, "render " + args, exit, words, **kw)
for v, words in [("4294967360x48", ["--size", "between 1 and 16384"]), ("0x10", ["--size"]), ("10x0", ["--size"]),
                 ("16385x16", ["--size"]), ("-5x10", ["--size"]), ("10x", ["--size"]), ("x10", ["--size"]),
                 ("axb", ["--size"]), ("10x10x10", ["--size"]), ("1024", ["--size", "WIDTHxHEIGHT"]),
                 ("1e3x10", ["--size"]), (" 10x10", ["--size"])]:
    cli("size-" + "".join(ch for ch in v if ch.isalnum()), "--size '%s' -q -o {dir}/o.exr" % v, 1, words)
cli("size-memory", "--size 16384x16384 -q -o {dir}/o.exr", 1, ["16384x16384", "would need about", "--max-memory"])
cli("size-memory-limit", "--size 2000x2000 --max-memory 64M -q -o {dir}/o.exr", 1, ["2000x2000", "limit of 64 MiB"])
for v in ["-1", "1e30", "18446744073709551616", "abc", "0x10", "+5", "''"]:
    cli("seed-" + ("".join(ch for ch in v if ch.isalnum()) or "empty"), "--seed %s --size 8x8 -q -o {dir}/o.exr" % v, 1, ["--seed"])
cli("seed-max-ok", "--seed 18446744073709551615 --size 8x8 --spp 1 -q -o {dir}/o.exr", 0, [])
for flag, v, words in [("--spp", "0", ["--spp"]), ("--ao-rays", "0", ["--ao-rays"]), ("--ao-rays", "5000", ["--ao-rays"]),
                       ("--target-error", "-1", ["--target-error"]), ("--target-error", "nan", ["--target-error"]),
                       ("--time-budget", "-1", ["--time-budget"]), ("--backend", "vulkan", ["--backend", "vulkan"]),
                       ("--repr", "cartoonish", ["--repr", "unknown representation"]), ("--ao", "ssdo", ["--ao"]),
                       ("--ao-distance", "-1", ["--ao-distance"]), ("--ao-distance", "abc", ["--ao-distance"]),
                       ("--ao-distance", "0", ["--ao-distance"]), ("--threads", "-1", ["--threads"]),
                       ("--max-memory", "0", ["--max-memory"]), ("--max-memory", "lots", ["--max-memory"]),
                       ("--max-memory", "8Q", ["--max-memory"]), ("--max-input-size", "-1G", ["--max-input-size"])]:
    cli("flag%s-%s" % (flag.replace("-", "_"), "".join(ch for ch in v if ch.isalnum())), "%s %s --size 8x8 -q -o {dir}/o.exr" % (flag, v), 1, words)
cli("ao-ray-with-rt", "--backend rt --ao ray --size 8x8 -q -o {dir}/o.exr", 2, ["--ao ray", "ocular render --help"])
cli("out-txt", "-q -o {dir}/o.txt", 1, ["-o", "must end in .exr"])
cli("out-proc", "--size 8x8 -q -o /proc/x.exr", 1, ["/proc/x.exr", "cannot create a file"])
cli("out-missing-folder", "--size 8x8 -q -o {dir}/no/such/o.exr", 1, ["does not exist"])
cli("out-is-folder", "--size 8x8 -q -o {dir}/d.exr", 1, ["d.exr", "is a folder"], setup="mkdir {dir}/d.exr")
cli("out-readonly-folder", "--size 8x8 -q -o {dir}/ro/o.exr", 1, ["cannot create a file"],
    setup="mkdir {dir}/ro && chmod 555 {dir}/ro && touch {dir}/ro/x 2>/dev/null && echo SKIP-AS-ROOT || true")
cli("repr-with-scene", "{root}/scenes/crambin_spacefill.json --repr ses -q -o {dir}/o.exr", 2, ["--repr applies"])
for flag, v in [("--selection", "protein"), ("--color", "chain"), ("--model", "2")]:
    cli("flag%s-with-scene" % flag.replace("-", "_"), "{root}/scenes/crambin_spacefill.json %s %s -q -o {dir}/o.exr" % (flag, v),
        2, [flag + " applies", "ocular render --help"])
for flag, v, words in [("--selection", "chain A & resi", ["selection", "column"]), ("--selection", "resid 1000", ["nothing to render"]),
                       ("--color", "reddish", ["--color", "reddish"]), ("--color", "uniform", ["--color"]),
                       ("--background", "#12345", ["--background"]), ("--background", "none", ["--background", "unknown color"]),
                       ("--model", "0", ["--model"]), ("--model", "7", ["model"]), ("--png-bits", "12", ["--png-bits"]),
                       ("--dpi", "0", ["--dpi"]), ("--dpi", "nan", ["--dpi"])]:
    cli("flag%s-%s" % (flag.replace("-", "_"), "".join(ch for ch in v if ch.isalnum())[:12]),
        "%s %s '%s' --size 8x8 -q -o {dir}/o.exr" % (CRN, flag, v), 1, words)
cli("input-limit", "%s --max-input-size 1K --size 8x8 -q -o {dir}/o.exr" % CRN, 1, ["1crn.pdb", "larger than the input limit of 1 KiB"])

# ---------------- structure files ----------------
PDB_OK = "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\nEND\n"
def struct_case(name, content, words, exit=1, fname="x.pdb", cmds=("render", "info", "area")):
    for cmd in cmds:
        extra = " -q --size 8x8 -o {dir}/o.exr" if cmd == "render" else ""
        case("structure-%s/%s" % (cmd, name), "%s {dir}/%s%s" % (cmd, fname, extra), exit, [fname] + words,
             files={fname: content})
struct_case("empty", "", ["empty file"])
struct_case("blank", "\n\n   \n", ["empty file"])
struct_case("binary-nul", {"hex": "0001020300ff"}, ["binary data"])
struct_case("text-then-nul", {"prefix": PDB_OK, "hex": "00"}, ["binary data"], cmds=("info",))
struct_case("not-a-structure", "hello world\n", ["unknown format"])
struct_case("gz-of-zeros", {"gzip_zeros": 20000000}, ["binary data", "gzip"], fname="x.pdb.gz")
case("structure-info/gz-of-blanks", "info {dir}/b.pdb.gz", 1, ["b.pdb.gz", "empty file", "blank"],
     files={"b.pdb.gz": {"gzip_blanks": 40000000}})
struct_case("gz-truncated", {"gzip_truncated_pdb": PDB_OK * 20}, ["truncated gzip"], fname="x.pdb.gz", cmds=("info",))
struct_case("gz-corrupt", {"hex": "1f8b0800000000000003ffffffffffffffff"}, ["gzip"], fname="x.pdb.gz", cmds=("info",))
struct_case("gz-name-not-gzip", PDB_OK, ["not gzip data"], fname="x.pdb.gz", cmds=("info",))
struct_case("bzip2", {"hex": "425a6839314159265359"}, ["bzip2"], cmds=("info",))
struct_case("compress-Z", {"hex": "1f9d90"}, [".Z"], cmds=("info",))
struct_case("pdb-letter-coordinate", "ATOM      1  N   THR A   1      17.047  14.0x9   3.625  1.00 13.79           N\n",
            [":1:", "y coordinate"])
struct_case("pdb-nan-coordinate", "ATOM      1  N   THR A   1         nan  14.099   3.625  1.00 13.79           N\n", [":1:"])
struct_case("pdb-short-line", "ATOM      1  N   THR A   1      17.047\n", [":1:"], cmds=("info", "area"))
struct_case("pdb-only-header", "HEADER    NOTHING\nEND\n", ["no atoms"], cmds=("info",))
CIF_HEAD = "data_x\nloop_\n" + "".join("_atom_site.%s\n" % t for t in ["group_PDB", "id", "type_symbol", "label_atom_id", "label_alt_id", "label_comp_id", "label_asym_id", "label_seq_id", "auth_seq_id", "occupancy", "B_iso_or_equiv", "Cartn_x", "Cartn_y", "Cartn_z"])
def cif_atom(i, el, name, x, y=0, z=0, res="GLY"):
    return "ATOM %d %s %s . %s A 1 1 1.0 10.0 %s %s %s\n" % (i, el, name, res, x, y, z)
struct_case("cif-huge-coordinate", CIF_HEAD + cif_atom(1, "N", "N", "1e300"), ["coordinate", "1e7"], fname="x.cif", cmds=("info",))
struct_case("cif-nan-coordinate", CIF_HEAD + cif_atom(1, "N", "N", "nan"), ["coordinate"], fname="x.cif", cmds=("info",))
struct_case("cif-no-atom-site", "data_x\n_cell.length_a 10\n", ["x.cif"], fname="x.cif", cmds=("info",))
struct_case("cif-unterminated-string", "data_x\n_cell.length_a 'abc\n", ["x.cif"], fname="x.cif", cmds=("info",))
struct_case("cif-missing-cartn", "data_x\nloop_\n_atom_site.group_PDB\n_atom_site.id\nATOM 1\n", ["x.cif"], fname="x.cif", cmds=("info",))
case("structure-info/missing", "info {dir}/none.pdb", 1, ["none.pdb", "no such file"])
case("structure-info/folder", "info {dir}", 1, ["is a folder"])
case("structure-info/dev-zero", "info /dev/zero", 1, ["/dev/zero", "binary data"])
case("structure-area/model-2-of-1", "area %s --model 2" % CRN, 1, ["model 2 requested"])
case("structure-area/model-0", "area %s --model 0" % CRN, 1, ["model"])
case("structure-area/single-residue-cif-is-protein", "area {dir}/one.cif", 0, ["total area"],
     files={"one.cif": CIF_HEAD + cif_atom(1, "N", "N", "0.000") + cif_atom(2, "C", "CA", "1.458") +
            cif_atom(3, "C", "C", "2.009", "1.420") + cif_atom(4, "O", "O", "1.251", "2.390")})
case("structure-info/input-limit", "info %s --max-input-size 100" % CRN, 1, ["larger than the input limit"])

# ---------------- radius files ----------------
def radii_case(name, content, words, exit=1):
    case("radii/" + name, "area %s --radii {dir}/r.txt" % CRN, exit, ["r.txt"] + words, files={"r.txt": content})
radii_case("two-fields", "ALA CA\n", [":1:", "3 fields"])
radii_case("four-fields", "ALA CA 1.9 x\n", [":1:", "3 fields"])
radii_case("zero", "* CA 0\n", [":1:", "radius '0'"])
radii_case("negative", "* CA -1\n", [":1:"])
radii_case("huge", "* CA 1e300\n", [":1:", "(0, 100]"])
radii_case("nan", "* CA nan\n", [":1:"])
radii_case("inf", "* CA inf\n", [":1:"])
radii_case("word", "* CA big\n", [":1:"])
radii_case("repeated", "* CA 1.9\n* ca 2.0\n", [":2:", "repeated entry"])
radii_case("empty", "", ["no radius entries"])
radii_case("comments-only", "# nothing\n\n", ["no radius entries"])
radii_case("binary", {"hex": "2a204341203100"}, ["binary data"])
radii_case("long-field", {"prefix": "* CA ", "repeat": "9", "count": 100000, "then": {"text": "x\n"}}, [":1:", "..."])
case("radii/missing", "area %s --radii {dir}/none.txt" % CRN, 1, ["none.txt", "no such file"])
case("radii/folder", "area %s --radii {dir}" % CRN, 1, ["is a folder"])
case("radii/ok-wildcard", "area %s --radii {dir}/r.txt --selection 'name CA'" % CRN, 0, ["total area"],
     files={"r.txt": "* CA 1.9\n"})

# ---------------- selections on the command line ----------------
for name, sel, words in [("unbalanced", "(protein", ["--selection", "expected ')'"]),
                         ("unknown-word", "proteins", ["--selection", "proteins"]),
                         ("empty", "", ["--selection", "empty expression"]),
                         ("range-open", "resid 5-", ["--selection", "5-"]),
                         ("range-reversed", "resid 10-5", ["--selection", "empty range"]),
                         ("index-letters", "index a-b", ["--selection"]),
                         ("and-alone", "and", ["--selection"]),
                         ("deep-parens", "(" * 600 + "all" + ")" * 600, ["--selection", "nested too deeply"]),
                         ("deep-not", "not " * 600 + "all", ["--selection", "nested too deeply"])]:
    case("selection/" + name, "area %s --selection '%s'" % (CRN, sel), 1, words)
case("selection/long-or-chain-ok", "area %s --selection '%s'" % (CRN, " or ".join(["name CA"] * 4000)), 0, ["total area"])
case("selection/long-echo-shortened", "area %s --selection '%s and )'" % (CRN, " or ".join(["name CA"] * 300)), 1,
     ["--selection", "...", "found ')'"])
case("selection/nothing-selected", "area %s --selection none" % CRN, 0, ["matches no atoms"])

# ---------------- area options ----------------
for name, args, words in [("surface", "--surface cartoon", ["--surface"]), ("probe-neg", "--probe -1", ["--probe"]),
                          ("probe-huge", "--probe 1e300", ["--probe"]), ("probe-nan", "--probe nan", ["--probe"]),
                          ("probe-vdw", "--surface vdw --probe 1", ["--probe applies"]),
                          ("spacing-zero", "--surface gaussian --spacing 0", ["--spacing"]),
                          ("spacing-huge", "--surface gaussian --spacing 1e300", ["--spacing"]),
                          ("radius-scale-huge", "--surface gaussian --radius-scale 1e300", ["--radius-scale"]),
                          ("isovalue-huge", "--surface gaussian --isovalue 1e6", ["--isovalue"]),
                          ("isovalue-nan", "--surface gaussian --isovalue nan", ["--isovalue"]),
                          ("mesher", "--surface gaussian --mesher marching", ["--mesher"]),
                          ("export-txt", "--surface gaussian --export-mesh {dir}/m.txt", ["--export-mesh"]),
                          ("export-proc", "--surface gaussian --export-mesh /proc/ocular-m.ply", ["/proc/ocular-m.ply", "cannot create"]),
                          ("export-vdb-folder", "--surface gaussian --export-vdb {dir}", ["is a folder"]),
                          ("spacing-not-gaussian", "--spacing 1", ["--spacing"]),
                          ("ses-probe-huge", "--surface ses --probe 500", ["--probe"]),
                          ("threads-neg", "--threads -3", ["--threads"])]:
    case("area/" + name, "area %s %s" % (CRN, args), 1, words)

# ---------------- compare ----------------
MAKE = "{ocular} render --size 8x8 --spp 1 -q -o {dir}/a.exr"
case("compare/missing-a", "compare {dir}/none.exr {dir}/none2.exr", 1, ["none.exr", "no such file"])
case("compare/folder", "compare {dir} {dir}", 1, ["is a folder"])
case("compare/text-file", "compare {dir}/t.exr {dir}/t.exr", 1, ["t.exr"], files={"t.exr": "not an image\n"})
case("compare/truncated", "compare {dir}/a.exr {dir}/t.exr", 1, ["t.exr"], setup=MAKE + " && head -c 400 {dir}/a.exr > {dir}/t.exr")
case("compare/png-not-exr", "compare {dir}/a.png {dir}/a.png", 1, ["a.png", "not an OpenEXR"], setup=MAKE)
case("compare/size-mismatch", "compare {dir}/a.exr {dir}/b.exr", 1, ["8x8", "9x8"],
     setup=MAKE + " && {ocular} render --size 9x8 --spp 1 -q -o {dir}/b.exr")
case("compare/declared-pixels-beyond-file", "compare {dir}/p.exr {dir}/p.exr", 1, ["p.exr", "more than any EXR compression"],
     files={"p.exr": {"hex": open(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                               "../fuzz/regressions/fuzz_exr/declared_pixels_beyond_file"), "rb").read().hex()}})
case("compare/fuzz-openexr_line_buffer_1_9GB", "compare {dir}/f.exr {dir}/f.exr", 1, ["f.exr", "2097160x8", "more than any EXR compression"],
     files={"f.exr": {"hex": open(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                               "../fuzz/regressions/fuzz_exr/openexr_line_buffer_1.9GB"), "rb").read().hex()}})
for reg in ["openexr_untyped_attribute_size_1.7GB", "openexr_string_attribute_size_1.8GB", "openexr_chlist_size_mismatch"]:
    case("compare/fuzz-" + reg.replace(".", "_"), "compare {dir}/f.exr {dir}/f.exr", 1, ["f.exr", "corrupt EXR header"],
         files={"f.exr": {"hex": open(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                   "../fuzz/regressions/fuzz_exr/" + reg), "rb").read().hex()}})
case("compare/band", "compare {dir}/a.exr {dir}/a.exr --band -1", 1, ["--band"], setup=MAKE)
case("compare/alpha", "compare {dir}/a.exr {dir}/a.exr --alpha 2", 1, ["--alpha"], setup=MAKE)
case("compare/report-uncreatable-folder", "compare {dir}/a.exr {dir}/a.exr --report /proc/ocular-report", 1, ["--report", "cannot create the folder"], setup=MAKE)
case("compare/missing-planes-said", "compare {dir}/a.exr {dir}/a.exr", 0, ["has no", "metrics are null"],
     setup=MAKE + " && {ocular} render {dir}/noaov.json -q -o {dir}/a.exr",
     files={"noaov.json": scene(', "aovs": [], "image": {"width": 8, "height": 8}, "render": {"spp": 1}')})

# ---------------- validate ----------------
case("validate/missing", "validate {dir}/none.json", 1, ["none.json"])
case("validate/bad-scene", "validate {dir}/s.json", 1, ["s.json", "$.image.width"], files={"s.json": scene(', "image": {"width": 0}')})
case("validate/scale-zero", "validate {root}/scenes/crambin_spacefill.json --scale 0", 1, ["--scale"])
case("validate/scale-17", "validate {root}/scenes/crambin_spacefill.json --scale 17", 1, ["--scale"])
case("validate/scale-memory", "validate {root}/scenes/crambin_spacefill.json --scale 16 --max-memory 4G --report {dir}/rep", 1,
     ["would need about", "--max-memory"])
case("validate/report-proc", "validate {root}/scenes/crambin_spacefill.json --report /proc/ocular-report", 1, ["--report"])

# ---------------- usage ----------------
case("usage/no-subcommand", "", 2, ["subcommand"])
case("usage/unknown-subcommand", "paint", 2, ["paint"])
case("usage/unknown-flag", "render --colour red", 2, ["--colour"])
case("usage/missing-value", "render --size", 2, ["--size"])
case("usage/info-no-file", "info", 2, ["structure"])

seen = set()
for c in cases:
    base = c["name"]; k = 2
    import re
    while re.sub("[^A-Za-z0-9]", "_", c["name"]) in seen:
        c["name"] = base + "-" + str(k); k += 1
    seen.add(re.sub("[^A-Za-z0-9]", "_", c["name"]))
json.dump(cases, open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "malformed_inputs.json"), "w"), indent=1)
print(len(cases))
