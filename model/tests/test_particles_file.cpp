// particles_file: the particles of a case from a CSV file next to it
// (model/case/particles_csv.h); the same particles as the YAML list give the
// same case, and every malformed file is refused naming the file, the line and
// the column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "model/case/case_error.h"
#include "model/case/particles_csv.h"
#include "test_support.h"

namespace demv::testing {
namespace {

namespace fs = std::filesystem;

const std::string kHead = R"(name: from_csv
time: {dt: 1.0e-7, steps: 10}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact: {normal: hertz, tangential: proposed, restitution: 0.9, friction: 0.3}
)";

class ParticlesFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("demv_particles_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  Case load(const std::string& csv) {
    write("p.csv", csv);
    return parse_case(kHead + "particles_file: p.csv\n", (dir_ / "case.yaml").string());
  }
  std::string error_of(const std::string& csv) {
    try {
      load(csv);
    } catch (const CaseError& e) {
      return e.what();
    }
    return "accepted";
  }
  fs::path dir_;
};

TEST_F(ParticlesFile, GivesTheSameParticlesAsTheList) {
  const Case a = load("id,material,radius,x,y,z,vx\n1,glass,1.0e-3,-0.0011,0,0,1\n2,glass,1.0e-3,0.0011,0,0,0\n");
  const Case b = parse_case(kHead + "particles:\n  - {id: 1, material: glass, radius: 1.0e-3, position: [-0.0011, 0, 0], "
                                    "velocity: [1, 0, 0]}\n  - {id: 2, material: glass, radius: 1.0e-3, "
                                    "position: [0.0011, 0, 0]}\n",
                            "b.yaml");
  ASSERT_EQ(a.particles.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.particles[k].id, b.particles[k].id);
    EXPECT_EQ(a.particles[k].radius, b.particles[k].radius);
    EXPECT_EQ(a.particles[k].position, b.particles[k].position);
    EXPECT_EQ(a.particles[k].velocity, b.particles[k].velocity);
    EXPECT_EQ(a.particles[k].angular_velocity, b.particles[k].angular_velocity);
  }
}

TEST_F(ParticlesFile, MalformedFilesNameTheLineAndColumn) {
  const std::string file = (dir_ / "p.csv").string();
  std::string e = error_of("id,material,radius,x,y\n1,glass,1e-3,0,0\n");
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("missing column 'z'"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z,q\n1,glass,1e-3,0,0,0,1\n");
  EXPECT_NE(e.find("unknown column 'q'"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n1,glass,1e-3,0,0,0\n2,glass,abc,0.01,0,0\n");
  EXPECT_NE(e.find("line 3 column radius"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n1,glass,1e-3,0,0,nan\n");
  EXPECT_NE(e.find("line 2 column z"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n1,glass,-1e-3,0,0,0\n");
  EXPECT_NE(e.find("(0, inf)"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n1,glass,1e-3,0,0\n");
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n1,steel,1e-3,0,0,0\n");
  EXPECT_NE(e.find("unknown material 'steel'"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n1,glass,1e-3,0,0,0\n1,glass,1e-3,0.01,0,0\n");
  EXPECT_NE(e.find("duplicate particle id 1"), std::string::npos) << e;
  e = error_of("id,material,radius,x,y,z\n");
  EXPECT_NE(e.find("no particles"), std::string::npos) << e;
}

TEST_F(ParticlesFile, MissingFileAndBothFormsAreRefused) {
  std::string e;
  try {
    parse_case(kHead + "particles_file: none.csv\n", (dir_ / "case.yaml").string());
  } catch (const CaseError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("cannot open the particles file"), std::string::npos) << e;
  write("p.csv", "id,material,radius,x,y,z\n1,glass,1e-3,0,0,0\n");
  e.clear();
  try {
    parse_case(kHead + "particles_file: p.csv\nparticles:\n  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 0]}\n",
               (dir_ / "case.yaml").string());
  } catch (const CaseError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("either particles or particles_file"), std::string::npos) << e;
}


// ---- RFC 4180 quoting, CRLF and a byte-order mark -----------------------------

std::vector<CaseParticle> parsed(const std::string& text) {
  std::istringstream in(text);
  return parse_particles_csv(in, "q.csv");
}

std::string refusal(const std::string& text) {
  try {
    parsed(text);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "accepted";
}

void expect_same_particles(const std::vector<CaseParticle>& a, const std::vector<CaseParticle>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].id, b[k].id) << k;
    EXPECT_EQ(a[k].material, b[k].material) << k;
    EXPECT_TRUE(same_bits(a[k].radius, b[k].radius)) << k;
    EXPECT_TRUE(same_bits(a[k].position, b[k].position)) << k;
    EXPECT_TRUE(same_bits(a[k].velocity, b[k].velocity)) << k;
    EXPECT_TRUE(same_bits(a[k].angular_velocity, b[k].angular_velocity)) << k;
  }
}

const std::string kPlain =
    "id,material,radius,x,y,z,vx\n1,glass,1.0e-3,-0.0011,0,0,1\n2,glass,0.001,0.0011,2.5e-4,0,-0.3\n";

TEST(ParticlesCsvQuoting, ABomCrlfAndQuotesGiveBitwiseTheSameParticles) {
  const std::vector<CaseParticle> plain = parsed(kPlain);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(plain[1].radius, 0.001);
  // a spreadsheet's export: BOM, CRLF, every value quoted (the numbers too)
  expect_same_particles(parsed("\xEF\xBB\xBF\"id\",\"material\",\"radius\",\"x\",\"y\",\"z\",\"vx\"\r\n"
                               "\"1\",\"glass\",\"1.0e-3\",\"-0.0011\",\"0\",\"0\",\"1\"\r\n"
                               "\"2\",\"glass\",\"0.001\",\"0.0011\",\"2.5e-4\",\"0\",\"-0.3\"\r\n"),
                        plain);
  // each on its own
  expect_same_particles(parsed("\xEF\xBB\xBF" + kPlain), plain);
  expect_same_particles(parsed("id,material,radius,x,y,z,vx\r\n1,glass,1.0e-3,-0.0011,0,0,1\r\n\r\n"
                               "2,glass,0.001,0.0011,2.5e-4,0,-0.3\r\n"),
                        plain);
  expect_same_particles(parsed("\"id\",material,\"radius\",x,y,z,\"vx\"\n1,glass,1.0e-3,-0.0011,0,0,1\n"
                               "2,glass,0.001,0.0011,2.5e-4,0,-0.3\n"),
                        plain);
  expect_same_particles(parsed("id,material,radius,x,y,z,vx\n1,\"glass\",1.0e-3,-0.0011,0,0,1\n"
                               "2,\"glass\",0.001,0.0011,2.5e-4,0,-0.3\n"),
                        plain);
  // spaces and tabs around a quoted value are dropped, as around an unquoted one
  expect_same_particles(parsed("id,material,radius,x,y,z,vx\n 1 ,\t\"glass\" ,1.0e-3,-0.0011,0,0,1\n"
                               "2, \"glass\"\t,\"0.001\" , 0.0011,2.5e-4,0,\"-0.3\"  \r\n"),
                        plain);
}

TEST(ParticlesCsvQuoting, QuotedTextIsKeptAsItIsWithDoubledQuotesAsOne) {
  const std::string h = "id,material,radius,x,y,z\n";
  const std::vector<CaseParticle> p = parsed(h + "1,\"glass, blue\",1e-3,0,0,0\n"  // a comma inside quotes
                                             "2,\"gl\"\"ass\",1e-3,0.01,0,0\n"     // "" is one quote
                                             "3,\"\"\"\",1e-3,0.02,0,0\n"          // a quote alone
                                             "4,\"\",1e-3,0.03,0,0\n"              // empty
                                             "5,\" glass \",1e-3,0.04,0,0\n"       // spaces inside are kept
                                             "6,\"a\"\"b\"\"\",1e-3,0.05,0,0\r\n"  // "" at the end, CRLF
                                             "7,\"verre \xC3\xA9\",1e-3,0.06,0,0\n");  // UTF-8
  ASSERT_EQ(p.size(), 7u);
  EXPECT_EQ(p[0].material, "glass, blue");
  EXPECT_EQ(p[1].material, "gl\"ass");
  EXPECT_EQ(p[2].material, "\"");
  EXPECT_EQ(p[3].material, "");
  EXPECT_EQ(p[4].material, " glass ");
  EXPECT_EQ(p[5].material, "a\"b\"");
  EXPECT_EQ(p[6].material, "verre \xC3\xA9");
  EXPECT_EQ(p[1].position, Vec3(0.01, 0, 0));
  // the unquoted trimming is what it was: spaces and tabs before, spaces, tabs and CRs after
  const std::vector<CaseParticle> u = parsed(h + " 7 ,\tglass \r, 1e-3\t,0,0,0\r\n");
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].id, 7);
  EXPECT_EQ(u[0].material, "glass");
  EXPECT_EQ(u[0].radius, 1e-3);
}

TEST(ParticlesCsvQuoting, NumbersInQuotesAreReadLikeTheUnquotedOnes) {
  const std::string h = "id,material,radius,x,y,z\n";
  expect_same_particles(parsed(h + "\"3\",glass,\"0.001\",\"0.1\",\"-2.5e-17\",\"1e+300\"\n"),
                        parsed(h + "3,glass,0.001,0.1,-2.5e-17,1e+300\n"));
  // the text between the quotes is the number: spaces in it are not dropped
  EXPECT_EQ(refusal(h + "1,glass,\" 1e-3\",0,0,0\n"),
            "q.csv: field 'line 2 column radius': ' 1e-3' is not a finite number");
  EXPECT_EQ(refusal(h + "\"1 \",glass,1e-3,0,0,0\n"),
            "q.csv: field 'line 2 column id': '1 ' is not a whole number in [0, 2147483647]");
  EXPECT_EQ(refusal(h + "1,glass,\"\",0,0,0\n"), "q.csv: field 'line 2 column radius': '' is not a finite number");
  EXPECT_EQ(refusal(h + "1,glass,1e-3,0,\"0,5\",0\n"), "q.csv: field 'line 2 column y': '0,5' is not a finite number");
}

TEST(ParticlesCsvQuoting, MalformedQuotingAndMisplacedBomsAreRefusedWithTheLineAndCharacter) {
  const std::string h = "id,material,radius,x,y,z\n";
  const std::string unclosed =
      "the quote that opens this value is not closed on its line (valid: \"text\", with \"\" for a quote inside it; "
      "a value cannot hold a line break)";
  EXPECT_EQ(refusal(h + "1,\"glass,1e-3,0,0,0\n"), "q.csv: field 'line 2 column material': character 3: " + unclosed);
  EXPECT_EQ(refusal(h + "1,glass,1e-3,0,0,0\n2,\"gl\"\"ass\"\",1e-3,0,0,0\r\n"),
            "q.csv: field 'line 3 column material': character 3: " + unclosed);
  // a line break inside quotes is not read: the quote is open at the end of its line
  EXPECT_EQ(refusal(h + "1,\"gl\nass\",1e-3,0,0,0\n"), "q.csv: field 'line 2 column material': character 3: " + unclosed);
  EXPECT_EQ(refusal("id,\"material,radius,x,y,z\n1,glass,1e-3,0,0,0\n"),
            "q.csv: field 'line 1 field 2': character 4: " + unclosed);
  // beyond the header's columns a value is named by its place
  EXPECT_EQ(refusal(h + "1,glass,1e-3,0,0,0,\"x\n"), "q.csv: field 'line 2 field 7': character 20: " + unclosed);

  const std::string after =
      " after the quote that closes this value (valid: a comma or the end of the line after a quoted value; \"\" "
      "inside the quotes for a quote)";
  EXPECT_EQ(refusal(h + "1,\"gl\"ass,1e-3,0,0,0\n"), "q.csv: field 'line 2 column material': character 7: text 'ass'" + after);
  EXPECT_EQ(refusal(h + "1,\"glass\" x \r,1e-3,0,0,0\n"),
            "q.csv: field 'line 2 column material': character 11: text 'x'" + after);
  EXPECT_EQ(refusal("id,material,\"radius\"x,x,y,z\n"), "q.csv: field 'line 1 field 3': character 21: text 'x'" + after);
  // characters, not bytes: the e-acute is two bytes and one character
  EXPECT_EQ(refusal(h + "1,\"\xC3\xA9\"x,1e-3,0,0,0\n"), "q.csv: field 'line 2 column material': character 6: text 'x'" + after);

  EXPECT_EQ(refusal(h + "1,gl\"ass,1e-3,0,0,0\n"),
            "q.csv: field 'line 2 column material': character 5: 'gl\"ass': a quote inside a value that is not quoted "
            "(valid: the whole value in quotes, the quote doubled: \"gl\"\"ass\")");
  EXPECT_EQ(refusal(h + "1,glass,1e-3\",0,0,0\n"),
            "q.csv: field 'line 2 column radius': character 13: '1e-3\"': a quote inside a value that is not quoted "
            "(valid: the whole value in quotes, the quote doubled: \"1e-3\"\"\")");
  EXPECT_EQ(refusal("id,mate\"rial,radius,x,y,z\n"),
            "q.csv: field 'line 1 field 2': character 8: 'mate\"rial': a quote inside a value that is not quoted "
            "(valid: the whole value in quotes, the quote doubled: \"mate\"\"rial\")");

  const std::string bom = "a UTF-8 byte-order mark, bytes EF BB BF (valid: one, as the first three bytes of the file)";
  EXPECT_EQ(refusal("\xEF\xBB\xBF\xEF\xBB\xBF" + h + "1,glass,1e-3,0,0,0\n"),
            "q.csv: field 'line 1 field 1': character 1: " + bom);
  EXPECT_EQ(refusal("id,material,\xEF\xBB\xBFradius,x,y,z\n"), "q.csv: field 'line 1 field 3': character 13: " + bom);
  // two files joined: the second one's mark starts a line
  EXPECT_EQ(refusal(h + "1,glass,1e-3,0,0,0\n\xEF\xBB\xBF" + h + "2,glass,1e-3,0.01,0,0\n"),
            "q.csv: field 'line 3 column id': character 1: " + bom);
  EXPECT_EQ(refusal(h + "1,gl\xEF\xBB\xBF" "ass,1e-3,0,0,0\n"), "q.csv: field 'line 2 column material': character 5: " + bom);
  EXPECT_EQ(refusal(h + "1,\"gl\xEF\xBB\xBF" "ass\",1e-3,0,0,0\n"),
            "q.csv: field 'line 2 column material': character 6: " + bom);
  EXPECT_EQ(refusal("\xEF\xBB\xBF"), "q.csv: empty file (a byte-order mark alone): expected the header id,material,radius,x,y,z");
  // a BOM then the header and nothing more is a file without particles, as without the BOM
  EXPECT_EQ(refusal("\xEF\xBB\xBF" + h), "q.csv: no particles (expected at least one line after the header)");
}

TEST_F(ParticlesFile, ASpreadsheetExportIsReadFromItsFile) {
  // the file's own bytes, read through the case: BOM, CRLF, quoted header and values
  const Case a = load("\xEF\xBB\xBF\"id\",\"material\",\"radius\",\"x\",\"y\",\"z\",\"vx\"\r\n"
                      "\"1\",\"glass\",\"1.0e-3\",\"-0.0011\",\"0\",\"0\",\"1\"\r\n"
                      "\"2\",\"glass\",\"0.001\",\"0.0011\",\"2.5e-4\",\"0\",\"-0.3\"\r\n");
  const Case b = load(kPlain);
  expect_same_particles(a.particles, b.particles);
  const std::string file = (dir_ / "p.csv").string();
  EXPECT_EQ(error_of("id,material,radius,x,y,z\r\n1,\"glass\"s,1e-3,0,0,0\r\n"),
            file + ": field 'line 2 column material': character 10: text 's' after the quote that closes this value "
                   "(valid: a comma or the end of the line after a quoted value; \"\" inside the quotes for a quote)");
  // a quoted material name still has to be one of the case's materials
  EXPECT_EQ(error_of("id,material,radius,x,y,z\n1,\"glass \",1e-3,0,0,0\n"),
            file + ": field 'column material': particle 1: unknown material 'glass '");
}

}  // namespace
}  // namespace demv::testing
