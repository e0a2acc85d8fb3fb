// Selection language on 1UBQ (expected counts from awk over the PDB records, see the
// comments) and on 1CWP (RNA), plus syntax errors and their messages.
#include <gtest/gtest.h>

#include <numeric>

#include "common/base/error.h"
#include "common/chem/selection.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

const Structure& ubiquitin() {
  static const Structure s = load_structure(test::scenes_dir() + "/structures/1ubq.pdb");
  return s;
}

size_t count(const Structure& s, const std::string& expr) {
  std::vector<uint8_t> m = evaluate_selection(s, expr);
  EXPECT_EQ(m.size(), s.atom_count());
  size_t n = 0;
  for (uint8_t v : m) {
    EXPECT_LE(v, 1);
    n += v;
  }
  return n;
}

std::string error_of(const std::string& expr) {
  std::string eval_msg, check_msg;
  try {
    check_selection_syntax(expr);
  } catch (const InputError& e) {
    check_msg = e.what();
  }
  try {
    evaluate_selection(ubiquitin(), expr);
  } catch (const InputError& e) {
    eval_msg = e.what();
  }
  EXPECT_EQ(check_msg, eval_msg);
  return eval_msg;
}

}  // namespace

// 1UBQ: 660 atoms = 602 protein + 58 HOH; 76 residues with complete backbones
// (304 N/CA/C/O ATOM records), 76 CA, 25 GLY atoms, 89 atoms with resSeq 10-20 or 25,
// elements 378 C, 105 N, 176 O, 1 S (awk over columns 13-16, 18-20, 23-26, 77-78).
TEST(Selection, Keywords) {
  const Structure& s = ubiquitin();
  EXPECT_EQ(count(s, "all"), 660u);
  EXPECT_EQ(count(s, "none"), 0u);
  EXPECT_EQ(count(s, "protein"), 602u);
  EXPECT_EQ(count(s, "water"), 58u);
  EXPECT_EQ(count(s, "hetero"), 58u);
  EXPECT_EQ(count(s, "nucleic"), 0u);
  EXPECT_EQ(count(s, "hydrogen"), 0u);
  EXPECT_EQ(count(s, "backbone"), 304u);
  EXPECT_EQ(count(s, "chain A"), 660u);
  EXPECT_EQ(count(s, "chain B"), 0u);
  EXPECT_EQ(count(s, "chain a"), 0u);  // chain names are case-sensitive
  EXPECT_EQ(count(s, "resname GLY"), 25u);
  EXPECT_EQ(count(s, "resname gly HOH"), 25u + 58u);
  EXPECT_EQ(count(s, "resid 10-20 25"), 89u);
  EXPECT_EQ(count(s, "resid 1"), 8u);  // MET 1
  EXPECT_EQ(count(s, "resid -5-0"), 0u);
  EXPECT_EQ(count(s, "index 0-99"), 100u);
  EXPECT_EQ(count(s, "index 0 5 659 700-800"), 3u);
  EXPECT_EQ(count(s, "element C"), 378u);
  EXPECT_EQ(count(s, "element C N O S"), 660u);
  EXPECT_EQ(count(s, "element s"), 1u);
  EXPECT_EQ(count(s, "name CA"), 76u);
  EXPECT_EQ(count(s, "name ca CB"), 76u + 70u);  // awk: 70 CB (6 GLY)
  std::vector<uint8_t> m = evaluate_selection(s, "index 3");
  EXPECT_EQ(std::accumulate(m.begin(), m.begin() + 3, 0), 0);
  EXPECT_EQ(m[3], 1);
}

TEST(Selection, OperatorsAndPrecedence) {
  const Structure& s = ubiquitin();
  EXPECT_EQ(count(s, "not water"), 602u);
  EXPECT_EQ(count(s, "protein and name CA"), 76u);
  EXPECT_EQ(count(s, "water or name CA"), 134u);
  // and binds tighter than or
  EXPECT_EQ(count(s, "water or protein and name CA"), 58u + 76u);
  EXPECT_EQ(count(s, "(water or protein) and name CA"), 76u);
  EXPECT_EQ(count(s, "name CA and protein or water"), 76u + 58u);
  // not binds tighter than and
  EXPECT_EQ(count(s, "not water and name CA"), 76u);
  EXPECT_EQ(count(s, "not (water and name O)"), 660u - 58u);
  EXPECT_EQ(count(s, "not not water"), 58u);
  EXPECT_EQ(count(s, "((( protein )))"), 602u);
  EXPECT_EQ(count(s, "(resid 1)or(resid 2)"), 8u + count(s, "resid 2"));
  EXPECT_EQ(count(s, "PROTEIN AND Name CA"), 76u);
  EXPECT_EQ(count(s, "hetero and not water"), 0u);
  EXPECT_EQ(count(s, "backbone and not name N CA C O"), 0u);
}

// 1CWP: chains A-C protein (3574 atoms), D-F RNA (210 atoms, 10 P).
TEST(Selection, NucleicAndChains) {
  Structure s = load_structure(test::scenes_dir() + "/structures/1cwp.ent");
  EXPECT_EQ(count(s, "nucleic"), 210u);
  EXPECT_EQ(count(s, "chain D E F"), 210u);
  EXPECT_EQ(count(s, "nucleic and element P"), 10u);
  EXPECT_EQ(count(s, "chain A B C and not protein"), 0u);
  EXPECT_EQ(count(s, "backbone"), count(s, "protein and name N CA C O"));
}

TEST(Selection, EmptyStructure) {
  Structure empty;
  EXPECT_TRUE(evaluate_selection(empty, "all").empty());
  EXPECT_TRUE(evaluate_selection(empty, "not chain A or index 0-5").empty());
}

TEST(Selection, SyntaxErrors) {
  EXPECT_EQ(error_of("chain A and"), "selection \"chain A and\" : expected a term after 'and' at column 12");
  EXPECT_EQ(error_of(""), "selection \"\" : empty expression at column 1");
  EXPECT_EQ(error_of("   "), "selection \"   \" : empty expression at column 4");
  EXPECT_EQ(error_of("proteins"), "selection \"proteins\" : unknown keyword 'proteins' at column 1");
  EXPECT_EQ(error_of("protein water"),
            "selection \"protein water\" : expected 'and', 'or' or the end of the expression, found "
            "'water' at column 9");
  EXPECT_EQ(error_of("(protein or water"),
            "selection \"(protein or water\" : expected ')' to close the '(' of column 1, found 'end "
            "of expression' at column 18");
  EXPECT_EQ(error_of("protein)"), "selection \"protein)\" : unexpected ')' at column 8");
  EXPECT_EQ(error_of("()"), "selection \"()\" : expected a term after '(', found ')' at column 2");
  EXPECT_EQ(error_of("not"), "selection \"not\" : expected a term after 'not' at column 4");
  EXPECT_EQ(error_of("and water"), "selection \"and water\" : expected a term, found 'and' at column 1");
  EXPECT_EQ(error_of("water or or protein"),
            "selection \"water or or protein\" : expected a term after 'or', found 'or' at column 10");
  EXPECT_EQ(error_of("chain"), "selection \"chain\" : expected chain names after 'chain' at column 6");
  EXPECT_EQ(error_of("resname and protein"),
            "selection \"resname and protein\" : expected residue names after 'resname' at column 9");
  EXPECT_EQ(error_of("name"), "selection \"name\" : expected atom names after 'name' at column 5");
  EXPECT_EQ(error_of("resid 1-x"),
            "selection \"resid 1-x\" : malformed residue number or range '1-x' at column 7");
  EXPECT_EQ(error_of("resid 20-10"),
            "selection \"resid 20-10\" : empty range '20-10' (the end is below the start) at column 7");
  EXPECT_EQ(error_of("index -1"), "selection \"index -1\" : malformed atom index or range '-1' at column 7");
  EXPECT_EQ(error_of("index"), "selection \"index\" : expected atom indices or ranges after 'index' at column 6");
  EXPECT_EQ(error_of("element C Qq"), "selection \"element C Qq\" : unknown element 'Qq' at column 11");
  EXPECT_EQ(error_of("element"), "selection \"element\" : expected element symbols after 'element' at column 8");
  EXPECT_EQ(error_of("resid"),
            "selection \"resid\" : expected residue numbers or ranges after 'resid' at column 6");
  std::string deep(600, '(');
  EXPECT_NE(error_of(deep + "all" + std::string(600, ')')).find("nested too deeply"), std::string::npos);
}

TEST(Selection, ValidSyntaxPasses) {
  for (const char* e : {"all", "not hydrogen", "chain A B and (resid 1-10 or resname ALA)",
                        "element Fe or name C1'", "resid -3--1 5", "index 0", "backbone or nucleic"})
    EXPECT_NO_THROW(check_selection_syntax(e)) << e;
}
