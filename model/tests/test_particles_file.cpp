// particles_file: the particles of a case from a CSV file next to it
// (model/case/particles_csv.h); the same particles as the YAML list give the
// same case, and every malformed file is refused naming the file, the line and
// the column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "model/case/case_error.h"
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

}  // namespace
}  // namespace demv::testing
