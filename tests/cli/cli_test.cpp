// End-to-end tests of the `ocular` command line: outputs, and one clear line (with a
// non-zero exit and no output file) for every kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "common/render/frame.h"
#include "common/render/image_io.h"
#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

namespace fs = std::filesystem;

size_t count_lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

// The error contract: exit code 1, exactly one line on stderr that contains `needle`,
// and no output image left behind.
void expect_input_error(const CommandResult& r, const std::string& needle, const std::string& dir) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("ocular: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    EXPECT_TRUE(ext != ".exr" && ext != ".png") << "left " << e.path();
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left " << e.path();
  }
}

std::vector<std::string> exr_channels(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  std::vector<std::string> names = in->spec().channelnames;
  in->close();
  return names;
}

TEST(Cli, DefaultRenderWritesExrAndPng) {
  std::string dir = make_temp_dir("cli_default");
  CommandResult r = run_ocular("render --size 96x72 --spp 8 --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  ASSERT_TRUE(file_exists(dir + "/ocular.exr"));
  ASSERT_TRUE(file_exists(dir + "/ocular.png"));
  std::vector<std::string> want = {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "AO", "AO_stderr",
                                   "albedo.R", "albedo.G", "albedo.B", "atom_id"};
  // OpenEXR stores channels sorted by name (readers see R G B A first): the names are
  // the contract, not their order in the file.
  std::vector<std::string> got = exr_channels(dir + "/ocular.exr");
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
}

TEST(Cli, StructureFileWithRepresentation) {
  std::string dir = make_temp_dir("cli_repr");
  std::string pdb = scenes_dir() + "/structures/1crn.pdb";
  CommandResult r = run_ocular("render '" + pdb + "' --repr ball-and-stick --size 64x48 --spp 2 -o bs.exr", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir + "/bs.exr"));
  EXPECT_TRUE(file_exists(dir + "/bs.png"));
  EXPECT_NE(r.err.find("wrote"), std::string::npos);  // the summary when not quiet
}

TEST(Cli, PngOnlyOutput) {
  std::string dir = make_temp_dir("cli_png");
  CommandResult r = run_ocular("render --size 32x24 --spp 1 -q -o only.png", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir + "/only.png"));
  EXPECT_FALSE(file_exists(dir + "/only.exr"));
}

TEST(Cli, InfoPrintsCounts) {
  CommandResult r = run_ocular("info '" + scenes_dir() + "/structures/1crn.pdb'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("327"), std::string::npos) << r.out;  // atoms
  EXPECT_NE(r.out.find("46"), std::string::npos) << r.out;   // residues
}

TEST(Cli, HelpEverywhere) {
  for (const char* a : {"--help", "render --help", "info --help"}) {
    CommandResult r = run_ocular(a);
    EXPECT_EQ(r.exit_code, 0) << a;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << a << ": " << r.out;
  }
}

TEST(Cli, MissingFile) {
  std::string dir = make_temp_dir("cli_missing");
  expect_input_error(run_ocular("render nope.pdb -q", dir), "nope.pdb", dir);
  expect_input_error(run_ocular("render nope.json -q", dir), "nope.json", dir);
}

TEST(Cli, EmptyFile) {
  std::string dir = make_temp_dir("cli_empty");
  write_file(dir + "/empty.pdb", "");
  expect_input_error(run_ocular("render empty.pdb -q", dir), "empty.pdb", dir);
  write_file(dir + "/empty.json", "");
  expect_input_error(run_ocular("render empty.json -q", dir), "empty.json", dir);
}

const char* kAtomLine = "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N\n";

TEST(Cli, TruncatedPdbLineNamesTheLine) {
  std::string dir = make_temp_dir("cli_trunc");
  write_file(dir + "/t.pdb", std::string(kAtomLine) + "ATOM      2  CA  THR A   1      16.967  12.7\n");
  CommandResult r = run_ocular("render t.pdb -q", dir);
  expect_input_error(r, "t.pdb", dir);
  EXPECT_NE(r.err.find(":2"), std::string::npos) << r.err;  // line 2
}

TEST(Cli, NanAndHugeCoordinates) {
  std::string dir = make_temp_dir("cli_nan");
  write_file(dir + "/nan.pdb",
             std::string(kAtomLine) + "ATOM      2  CA  THR A   1         nan  12.784   4.338  1.00 10.80           C\n");
  CommandResult r = run_ocular("render nan.pdb -q", dir);
  expect_input_error(r, "nan.pdb", dir);
  write_file(dir + "/huge.cif",
             "data_x\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
             "_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n_atom_site.Cartn_x\n"
             "_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n"
             "ATOM 1 C CA ALA A 1 1e30 0 0 1 10\n");
  r = run_ocular("render huge.cif -q", dir);
  expect_input_error(r, "huge.cif", dir);
}

TEST(Cli, UnknownRepresentation) {
  std::string dir = make_temp_dir("cli_repr_bad");
  expect_input_error(run_ocular("render --repr cartoonish -q", dir), "cartoonish", dir);
  write_file(dir + "/s.json", "{\"structures\": [\"" + scenes_dir() +
                                  "/structures/1crn.pdb\"], \"representations\": [{\"type\": \"spacefil\"}]}");
  CommandResult r = run_ocular("render s.json -q", dir);
  expect_input_error(r, "spacefil", dir);
  EXPECT_NE(r.err.find("$.representations[0].type"), std::string::npos) << r.err;
}

TEST(Cli, ZeroSizeImage) {
  std::string dir = make_temp_dir("cli_zero");
  expect_input_error(run_ocular("render --size 0x0 -q", dir), "--size", dir);
  write_file(dir + "/z.json", "{\"structures\": [\"" + scenes_dir() +
                                  "/structures/1crn.pdb\"], \"representations\": [{\"type\": \"spacefill\"}],"
                                  " \"image\": {\"width\": 0, \"height\": 10}}");
  expect_input_error(run_ocular("render z.json -q", dir), "$.image.width", dir);
}

TEST(Cli, NegativeRadiusAndProbe) {
  std::string dir = make_temp_dir("cli_neg");
  std::string head = "{\"structures\": [\"" + scenes_dir() + "/structures/1crn.pdb\"], \"representations\": [";
  write_file(dir + "/p.json", head + "{\"type\": \"sas\", \"probe_radius_A\": -1.4}]}");
  expect_input_error(run_ocular("render p.json -q", dir), "probe_radius_A", dir);
  write_file(dir + "/r.json", head + "{\"type\": \"sticks\", \"stick_radius_A\": -0.2}]}");
  expect_input_error(run_ocular("render r.json -q", dir), "stick_radius_A", dir);
}

TEST(Cli, UnknownSceneKeyHasItsPath) {
  std::string dir = make_temp_dir("cli_key");
  write_file(dir + "/k.json", "{\"structures\": [\"" + scenes_dir() +
                                  "/structures/1crn.pdb\"], \"representations\": [{\"type\": \"spacefill\","
                                  " \"colour\": \"chain\"}]}");
  CommandResult r = run_ocular("render k.json -q", dir);
  expect_input_error(r, "$.representations[0].colour", dir);
}

TEST(Cli, BadSelection) {
  std::string dir = make_temp_dir("cli_sel");
  write_file(dir + "/s.json", "{\"structures\": [\"" + scenes_dir() +
                                  "/structures/1crn.pdb\"], \"representations\": [{\"type\": \"spacefill\","
                                  " \"selection\": \"chain A and\"}]}");
  expect_input_error(run_ocular("render s.json -q", dir), "chain A and", dir);
}

TEST(Cli, BadOptionValues) {
  std::string dir = make_temp_dir("cli_opts");
  expect_input_error(run_ocular("render --spp 0 -q", dir), "--spp", dir);
  expect_input_error(run_ocular("render --backend warp -q", dir), "--backend", dir);
  expect_input_error(run_ocular("render -o out.tiff -q", dir), "out.tiff", dir);
  expect_input_error(run_ocular("render -q -o missing_dir/out.exr --size 8x8 --spp 1", dir), "missing_dir", dir);
  CommandResult r = run_ocular("render --spp banana", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
}

TEST(Cli, FailedRenderKeepsThePreviousImage) {
  // An existing output is replaced only by a complete new one.
  std::string dir = make_temp_dir("cli_keep");
  ASSERT_EQ(run_ocular("render --size 16x12 --spp 1 -q -o keep.exr", dir).exit_code, 0);
  auto before = fs::file_size(dir + "/keep.exr");
  write_file(dir + "/bad.pdb", "garbage\n");
  CommandResult r = run_ocular("render bad.pdb --size 16x12 --spp 1 -q -o keep.exr", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(fs::file_size(dir + "/keep.exr"), before);
}

// The render command line structural biologists expect: waters left out by default,
// --selection, --color, --model, --background transparent (an EXR that composites: RGB
// premultiplied, (0, 0, 0, 0) where nothing is; a PNG with alpha), and the provenance
// a compositor reads (worldToCamera/worldToNDC, camera, units, version, scene hash).
TEST(CliRender, SelectionColorModelBackgroundAndProvenance) {
  const std::string dir = make_temp_dir("cli_render_flags");
  const std::string ubq = scenes_dir() + "/structures/1ubq.pdb";  // 602 protein atoms, then 58 waters
  auto max_id = [](const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return -2;
    const OIIO::ImageSpec spec = in->spec();
    int c = -1;
    for (int k = 0; k < spec.nchannels; ++k)
      if (spec.channelnames[size_t(k)] == "atom_id") c = k;
    std::vector<float> px(spec.image_pixels() * size_t(spec.nchannels));
    if (c < 0 || !in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return -2;
    int m = -1;
    for (size_t p = 0; p < spec.image_pixels(); ++p) m = std::max(m, int(px[p * size_t(spec.nchannels) + size_t(c)]));
    return m;
  };
  CommandResult r = run_ocular("render " + ubq + " --size 160x120 --spp 1 -q -o " + dir + "/default.exr");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(max_id(dir + "/default.exr"), 500);
  EXPECT_LT(max_id(dir + "/default.exr"), 602);  // no water drawn
  r = run_ocular("render " + ubq + " --selection all --size 160x120 --spp 1 -q -o " + dir + "/all.exr");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(max_id(dir + "/all.exr"), 602);  // the waters float around the protein
  r = run_ocular("render " + ubq + " --selection 'chain A & resi 10-20' --size 160x120 --spp 1 -q -o " + dir +
                 "/sel.exr");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Frame sel = read_exr(dir + "/sel.exr");
  int x0 = sel.width, x1 = -1, y0 = sel.height, y1 = -1;
  for (size_t p = 0; p < sel.pixel_count(); ++p) {
    if (sel.atom_id[p] < 0) continue;
    EXPECT_TRUE(sel.atom_id[p] >= 74 && sel.atom_id[p] <= 154) << sel.atom_id[p];  // residues 10-20 only
    const int x = int(p % size_t(sel.width)), y = int(p / size_t(sel.width));
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  // Framed on what is drawn (not small and off-centre): it spans most of one image
  // direction and is centred in both.
  ASSERT_GE(x1, 0);
  EXPECT_GT(std::max(double(x1 - x0 + 1) / sel.width, double(y1 - y0 + 1) / sel.height), 0.8);
  EXPECT_NEAR(0.5 * (x0 + x1 + 1), 0.5 * sel.width, 0.15 * sel.width);
  EXPECT_NEAR(0.5 * (y0 + y1 + 1), 0.5 * sel.height, 0.15 * sel.height);

  r = run_ocular("render " + ubq + " --color hotpink --background transparent --png-bits 16 --dpi 300 --size 160x120 "
                 "--spp 1 -q -o " + dir + "/t.exr");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto in = OIIO::ImageInput::open(dir + "/t.exr");
  ASSERT_TRUE(in);
  const OIIO::ImageSpec spec = in->spec();
  EXPECT_EQ(spec.get_string_attribute("ocular:background"), "transparent");
  EXPECT_EQ(std::string(spec.get_string_attribute("ocular:units")).find("Angstrom"), 0u);
  EXPECT_EQ(spec.get_string_attribute("ocular:version"), std::string(OCULAR_VERSION_FOR_TESTS));
  EXPECT_EQ(spec.get_string_attribute("ocular:scene_hash").size(), 16u);
  EXPECT_EQ(spec.get_string_attribute("ocular:camera_projection"), "perspective");
  for (const char* m : {"worldToCamera", "worldToNDC"}) {
    const OIIO::ParamValue* p = spec.find_attribute(m);
    ASSERT_TRUE(p) << m;
    EXPECT_EQ(p->type(), OIIO::TypeMatrix44) << m;
  }
  std::vector<float> px(spec.image_pixels() * size_t(spec.nchannels));
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(px[size_t(c)], 0.0f) << c;  // the corner: nothing, (0, 0, 0, 0)
  in.reset();
  in = OIIO::ImageInput::open(dir + "/t.png");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 4);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  EXPECT_NEAR(in->spec().get_float_attribute("XResolution"), 300.0f, 0.01f);
  in.reset();
  // hotpink is PyMOL's (1, 0, 0.5): covered pixels are pink, premultiplied (R >= B, no green)
  const Frame t = read_exr(dir + "/t.exr");
  for (size_t p = 0; p < t.pixel_count(); ++p)
    if (t.rgba[4 * p + 3] == 1.0f) {
      EXPECT_LT(t.rgba[4 * p + 1], 0.5f * t.rgba[4 * p + 0] + 0.05f) << p;
      break;
    }

  // --model on a single-model file: 1 works, 2 is refused naming the file.
  r = run_ocular("render " + ubq + " --model 2 --size 16x16 --spp 1 -q -o " + dir + "/m.exr");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("1ubq.pdb"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/m.exr"));
  r = run_ocular("render " + ubq + " --model 1 --size 16x16 --spp 1 -q -o " + dir + "/m.exr");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::remove_all(dir);
}

// `ocular info --json`: the text's facts as one JSON object, counts as integers.
TEST(CliInfo, JsonHasTheTextsFacts) {
  CommandResult r = run_ocular("info " + scenes_dir() + "/structures/1ubq.pdb --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format_version"], 1);
  EXPECT_EQ(j["atoms"]["total"], 660);
  EXPECT_EQ(j["atoms"]["protein"], 602);
  EXPECT_EQ(j["atoms"]["water"], 58);
  EXPECT_EQ(j["residues"], 134);  // 76 amino acids + 58 waters
  EXPECT_EQ(j["chains"], nlohmann::json::array({"A"}));
  EXPECT_TRUE(j["bonds"].is_number_integer());
  const CommandResult text = run_ocular("info " + scenes_dir() + "/structures/1ubq.pdb");
  EXPECT_NE(text.out.find("bonds: " + std::to_string(int(j["bonds"])) + "\n"), std::string::npos) << text.out;
  ASSERT_TRUE(j["bounding_box"].is_object());
  EXPECT_NEAR(double(j["bounding_box"]["size_A"][0]), double(j["bounding_box"]["max_A"][0]) - double(j["bounding_box"]["min_A"][0]), 1e-9);
}

// The launcher: help and version without loading a module, each subcommand's help from its
// module, and a missing module named with exit 3 (a copy of the launcher alone).
TEST(CliLauncher, HelpVersionAndAMissingModule) {
  CommandResult r = run_ocular("--help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* sub : {"render", "info", "compare", "validate", "area", "--max-memory"})
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
  r = run_ocular("--version");
  EXPECT_EQ(r.out, "ocular " + std::string(OCULAR_VERSION_FOR_TESTS) + "\n");
  r = run_ocular("--max-memory 8G render --help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--selection"), std::string::npos);
  EXPECT_EQ(run_ocular("--bogus").exit_code, 2);

  const std::string dir = make_temp_dir("cli_launcher");
  fs::copy_file(ocular_binary(), dir + "/ocular");
  const std::string cmd = dir + "/ocular info " + scenes_dir() + "/structures/1crn.pdb > /dev/null 2> " + dir + "/err";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << status;
  std::ifstream in(dir + "/err");
  const std::string err((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(err.find("cannot load the 'info' module (ocular-info.so)"), std::string::npos) << err;
  EXPECT_EQ(count_lines(err), 1u) << err;
  fs::remove_all(dir);
}

// `ocular area`'s exact surfaces load no grid library: its module needs neither OpenVDB
// nor rt (nor their module), and --surface gaussian loads ocular-area-grids.so beside it,
// named with exit 3 when it is missing.
TEST(CliLauncher, AreaLoadsTheGridModuleOnlyForGaussian) {
  const fs::path bin = fs::path(ocular_binary()).parent_path();
  const std::string needed = bin.string() + "/ocular-area.so";
  const std::string dir = make_temp_dir("cli_area_modules");
  const std::string readelf = "readelf -d '" + needed + "' > " + dir + "/needed 2>&1";
  ASSERT_EQ(std::system(readelf.c_str()), 0) << "readelf (binutils) is needed for this test";
  {
    std::ifstream in(dir + "/needed");
    const std::string libs((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(libs.find("NEEDED"), std::string::npos) << libs;
    for (const char* heavy : {"openvdb", "OpenCL", "EGL", "OpenImageIO", "embree"})
      EXPECT_EQ(libs.find(heavy), std::string::npos) << heavy << " in " << libs;
  }
  fs::copy_file(ocular_binary(), dir + "/ocular");
  fs::copy_file(needed, dir + "/ocular-area.so");
  const std::string crn = scenes_dir() + "/structures/1crn.pdb";
  const std::string sas = dir + "/ocular area " + crn + " --json > " + dir + "/out 2> " + dir + "/err";
  int status = std::system(sas.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  const std::string gauss = dir + "/ocular area " + crn + " --surface gaussian > /dev/null 2> " + dir + "/err";
  status = std::system(gauss.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << status;
  std::ifstream in(dir + "/err");
  const std::string err((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(err.find("cannot load the module ocular-area-grids.so"), std::string::npos) << err;
  EXPECT_EQ(count_lines(err), 1u) << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ocular::test
