// End-to-end tests of `ocular area`: text and JSON output, every parameter printed, the
// per-atom list summing to the total, closed forms through the command line, and one
// clear error line for each bad input; the Gaussian surface's mesh area (OpenVDB mesher,
// CPU) against a single atom's sphere, and mesh export.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool area_registered() {
  static const bool yes = run_ocular("area --help").exit_code == 0;
  return yes;
}
#define REQUIRE_AREA_COMMAND() ASSERT_TRUE(area_registered()) << "`ocular area` is not registered in this build"

std::string structure(const std::string& f) { return "'" + scenes_dir() + "/structures/" + f + "'"; }

void expect_input_error(const CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("ocular: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// A one-atom or two-atom PDB file (carbon atoms of ALA: ProtOr CA 1.88, CB 1.88).
std::string write_pdb(const std::string& dir, double dx) {
  char line2[100];
  std::snprintf(line2, sizeof line2, "ATOM      2  CB  ALA A   1    %8.3f   0.000   0.000  1.00  0.00           C\n", dx);
  std::string text = "ATOM      1  CA  ALA A   1       0.000   0.000   0.000  1.00  0.00           C\n";
  if (dx > 0) text += line2;
  text += "END\n";
  std::string path = dir + "/atoms.pdb";
  write_file(path, text);
  return path;
}

TEST(CliArea, JsonDefaultsAreFreeSasas) {
  REQUIRE_AREA_COMMAND();
  CommandResult r = run_ocular("area " + structure("1crn.pdb") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["surface"], "sas");
  EXPECT_EQ(j["probe_A"], 1.4);
  EXPECT_EQ(j["radii"], "protor");
  EXPECT_EQ(j["selection"], "not hetero and not hydrogen");
  EXPECT_EQ(j["atoms"], 327);
  EXPECT_EQ(j["fallback_radii"], 0);
  double total = j["total_area_A2"];
  EXPECT_GT(total, 2900);  // sanity; the exact value is checked against FreeSASA elsewhere
  EXPECT_LT(total, 3100);
  EXPECT_FALSE(j.contains("per_atom"));
}

TEST(CliArea, PerAtomSumsToTotal) {
  REQUIRE_AREA_COMMAND();
  CommandResult r = run_ocular("area " + structure("1ubq.pdb") + " --json --per-atom --surface vdw --radii bondi");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["surface"], "vdw");
  EXPECT_EQ(j["probe_A"], 0.0);
  ASSERT_EQ(j["per_atom"].size(), size_t(j["atoms"]));
  double sum = 0;
  for (const auto& a : j["per_atom"]) {
    for (const char* k : {"index", "chain", "resname", "resid", "name", "area_A2"}) EXPECT_TRUE(a.contains(k)) << k;
    sum += double(a["area_A2"]);
  }
  EXPECT_NEAR(sum, double(j["total_area_A2"]), 1e-9 * sum);
}

TEST(CliArea, ClosedFormsThroughTheCommand) {
  REQUIRE_AREA_COMMAND();
  std::string dir = make_temp_dir("cli_area");
  // One atom: 4 pi (1.88 + probe)^2.
  std::string one = write_pdb(dir, 0);
  for (double probe : {0.0, 1.4, 3.0}) {
    CommandResult r = run_ocular("area '" + one + "' --json --probe " + std::to_string(probe));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    double R = 1.88 + probe;
    EXPECT_NEAR(double(nlohmann::json::parse(r.out)["total_area_A2"]), 4 * kPi * R * R, 1e-9 * 4 * kPi * R * R);
  }
  // Two atoms 2.5 A apart, vdw: each loses a cap 2 pi r h, h = r - d/2.
  std::string two = write_pdb(dir, 2.5);
  CommandResult r = run_ocular("area '" + two + "' --json --surface vdw");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double rr = 1.88, h = rr - 1.25;
  EXPECT_NEAR(double(nlohmann::json::parse(r.out)["total_area_A2"]), 2 * (4 * kPi * rr * rr - 2 * kPi * rr * h), 1e-9 * 50);
}

TEST(CliArea, TextPrintsEveryParameter) {
  REQUIRE_AREA_COMMAND();
  CommandResult r = run_ocular("area " + structure("1crn.pdb") + " --probe 1.2 --selection 'resid 1-10'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"surface: sas", "probe 1.2 A", "radii: protor", "selection: resid 1-10", "total area:", "method: exact"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << " in " << r.out;
}

TEST(CliArea, EmptySelectionIsStatedNotAnError) {
  REQUIRE_AREA_COMMAND();
  CommandResult r = run_ocular("area " + structure("1crn.pdb") + " --selection none --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["atoms"], 0);
  EXPECT_EQ(j["total_area_A2"], 0.0);
  EXPECT_NE(r.err.find("selection \"none\" matches no atom"), std::string::npos) << r.err;
}

// `ocular area --json` is a contract: the same top-level keys whatever the surface, a
// format_version, counts as integers.
TEST(CliArea, JsonKeysAreStableAcrossSurfaces) {
  REQUIRE_AREA_COMMAND();
  const char* common[] = {"format_version", "structure", "model", "surface", "probe_A", "radii", "selection",
                          "method", "atoms", "fallback_radii", "total_area_A2", "volume_A3", "time_s"};
  for (const char* surface : {"vdw", "sas", "ses", "gaussian"}) {
    CommandResult r = run_ocular("area " + structure("1crn.pdb") + " --surface " + surface + " --json");
    ASSERT_EQ(r.exit_code, 0) << surface << ": " << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* k : common) EXPECT_TRUE(j.contains(k)) << surface << " lacks " << k;
    EXPECT_EQ(j["format_version"], 1) << surface;
    EXPECT_EQ(j["surface"], surface);
    EXPECT_TRUE(j["atoms"].is_number_integer() && j["fallback_radii"].is_number_integer()) << surface;
    EXPECT_TRUE(j["time_s"].is_number() && j["time_s"] >= 0) << surface;
    EXPECT_EQ(j["volume_A3"].is_number(), std::string(surface) == "ses") << surface;  // exact SES volume only
  }
}

TEST(CliArea, BadInputsGiveOneLine) {
  REQUIRE_AREA_COMMAND();
  std::string s = structure("1crn.pdb");
  expect_input_error(run_ocular("area " + s + " --surface gaussian --probe 1"), "--probe does not apply");
  expect_input_error(run_ocular("area " + s + " --surface gaussian --spacing 0"), "--spacing");
  expect_input_error(run_ocular("area " + s + " --surface gaussian --mesher foo"), "--mesher 'foo'");
  expect_input_error(run_ocular("area " + s + " --mesher rt"), "--mesher applies to --surface gaussian");
  expect_input_error(run_ocular("area " + s + " --surface gaussian --export-mesh x.stl"), "x.stl");
  expect_input_error(run_ocular("area " + s + " --surface gaussian --spacing 0.0001"), "GiB");
  expect_input_error(run_ocular("area " + s + " --surface ses --probe -1"), "--probe");
  expect_input_error(run_ocular("area " + s + " --surface foo"), "--surface 'foo'");
  expect_input_error(run_ocular("area " + s + " --spacing 0.5"), "--spacing applies to --surface gaussian");
  expect_input_error(run_ocular("area " + s + " --isovalue 1"), "--isovalue applies to --surface gaussian");
  expect_input_error(run_ocular("area " + s + " --surface vdw --probe 1.4"), "--probe applies to --surface sas");
  expect_input_error(run_ocular("area " + s + " --probe -1"), "--probe");
  expect_input_error(run_ocular("area " + s + " --selection 'chain'"), "selection");
  expect_input_error(run_ocular("area /nonexistent.pdb"), "/nonexistent.pdb");
  std::string dir = make_temp_dir("cli_area_radii");
  write_file(dir + "/bad.txt", "ALA CA 1.8\nALA CB\n");
  expect_input_error(run_ocular("area " + s + " --radii '" + dir + "/bad.txt'"), "bad.txt:2:");
}

TEST(CliArea, RadiiFileChangesTheArea) {
  REQUIRE_AREA_COMMAND();
  std::string dir = make_temp_dir("cli_area_table");
  write_file(dir + "/r.txt", "* CA 1.88\n* CB 1.88\n");
  std::string two = write_pdb(dir, 2.5);
  CommandResult r = run_ocular("area '" + two + "' --json --surface vdw --radii '" + dir + "/r.txt'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CommandResult p = run_ocular("area '" + two + "' --json --surface vdw");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_DOUBLE_EQ(double(nlohmann::json::parse(r.out)["total_area_A2"]),
                   double(nlohmann::json::parse(p.out)["total_area_A2"]));
  write_file(dir + "/r2.txt", "* CA 1.5\n");  // CB falls back to carbon's 1.70 with a warning
  CommandResult q = run_ocular("area '" + two + "' --json --surface vdw --radii '" + dir + "/r2.txt'");
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(nlohmann::json::parse(q.out)["fallback_radii"], 1);
  EXPECT_NE(q.err.find("warning"), std::string::npos) << q.err;
}

// FreeSASA's own classifier file (Debian's protor.config) as --radii gives the default
// (built-in ProtOr) area of the same structure.
TEST(CliArea, FreeSasaProtorConfigEqualsDefault) {
  REQUIRE_AREA_COMMAND();
  const std::string config = "/usr/share/freesasa/protor.config";
  if (!std::filesystem::exists(config)) GTEST_SKIP() << config << " is absent (Debian package freesasa)";
  CommandResult d = run_ocular("area " + structure("1ubq.pdb") + " --json");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  CommandResult c = run_ocular("area " + structure("1ubq.pdb") + " --json --radii " + config);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const nlohmann::json jd = nlohmann::json::parse(d.out), jc = nlohmann::json::parse(c.out);
  EXPECT_EQ(jc["radii"], config);
  EXPECT_EQ(jc["atoms"], jd["atoms"]);
  EXPECT_EQ(jc["fallback_radii"], 0);
  const double want = jd["total_area_A2"], got = jc["total_area_A2"];
  EXPECT_GT(want, 4000.0);
  EXPECT_NEAR(got, want, 1e-9 * want);
}

// One atom: the Gaussian surface is the sphere of radius alpha sqrt(-2 ln I); the mesh
// area converges to its area (second order in the spacing), and the mesh exports.
TEST(CliArea, GaussianSingleAtomMeshAreaConverges) {
  REQUIRE_AREA_COMMAND();
  std::string dir = make_temp_dir("cli_area_gauss");
  write_file(dir + "/one.pdb", "ATOM      1  CA  ALA A   1       1.000   2.000   3.000  1.00  0.00           C\nEND\n");
  const double alpha = 1.5 * 1.70, iso = 0.3;
  const double R = alpha * std::sqrt(-2 * std::log(iso)), exact = 4 * kPi * R * R;
  double last_err = 1e9;
  for (double h : {R / 5, R / 10, R / 20}) {
    char opts[160];
    std::snprintf(opts, sizeof opts, " --surface gaussian --radius-scale 1.5 --isovalue 0.3 --spacing %.6f --json", h);
    CommandResult r = run_ocular("area '" + dir + "/one.pdb'" + opts);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["surface"], "gaussian");
    EXPECT_EQ(j["radii"], "bondi");
    EXPECT_EQ(j["meshes"][0]["mesher"], "vdb");
    const double err = std::abs(j["total_area_A2"].get<double>() - exact) / exact;
    EXPECT_LT(err, 0.03) << h;
    EXPECT_LT(err, last_err * 0.5) << h;  // second order: about 4x per halving
    last_err = err;
  }
  CommandResult e = run_ocular("area '" + dir + "/one.pdb' --surface gaussian --export-mesh '" + dir + "/one.ply'");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_TRUE(file_exists(dir + "/one.ply"));
  CommandResult v = run_ocular("area '" + dir + "/one.pdb' --surface gaussian --export-vdb '" + dir + "/one.vdb'");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_TRUE(file_exists(dir + "/one.vdb"));
  expect_input_error(run_ocular("area '" + dir + "/one.pdb' --surface gaussian --export-vdb '" + dir + "/x.raw'"),
                     "x.raw");
  expect_input_error(run_ocular("area '" + dir + "/one.pdb' --export-vdb '" + dir + "/x.vdb'"), "--export-vdb applies");
  EXPECT_NE(e.out.find("mesh vdb"), std::string::npos) << e.out;
  // An isovalue above the density everywhere: an empty surface, stated.
  CommandResult z = run_ocular("area '" + dir + "/one.pdb' --surface gaussian --isovalue 2 --json");
  ASSERT_EQ(z.exit_code, 0) << z.err;
  EXPECT_EQ(nlohmann::json::parse(z.out)["total_area_A2"], 0.0);
  EXPECT_NE(z.out.find("empty surface"), std::string::npos) << z.out;
}

// The SES through the command line: the same keys as the other surfaces plus volume_A3;
// per-atom areas sum to the total; its area is below the vdW union's.
TEST(CliArea, SesJsonKeysAndBounds) {
  REQUIRE_AREA_COMMAND();
  const std::string s = structure("1crn.pdb");
  CommandResult r = run_ocular("area " + s + " --surface ses --per-atom --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["surface"], "ses");
  EXPECT_EQ(j["probe_A"], 1.4);
  EXPECT_EQ(j["atoms"], 327);
  ASSERT_TRUE(j.contains("volume_A3"));
  double sum = 0;
  for (const auto& a : j["per_atom"]) sum += a["area_A2"].get<double>();
  EXPECT_NEAR(sum, j["total_area_A2"].get<double>(), 1e-6 * j["total_area_A2"].get<double>());
  CommandResult v = run_ocular("area " + s + " --surface vdw --json");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_LT(j["total_area_A2"].get<double>(), nlohmann::json::parse(v.out)["total_area_A2"].get<double>());
  EXPECT_GT(j["volume_A3"].get<double>(), 0.0);
}

}  // namespace
}  // namespace ocular::test
