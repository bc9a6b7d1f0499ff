// `demv run` end to end: the output files and their exact columns, 17
// significant digits, summary.json's keys, and no output at all for bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string first_line(const fs::path& p) {
  std::ifstream f(p);
  std::string l;
  std::getline(f, l);
  return l;
}

int demv(const std::string& args) {
  const std::string cmd = std::string(DEMV_BIN) + " " + args + " > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("demv_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const std::string kCase = std::string(DEMV_SOURCE_DIR) + "/cases/oblique_binary_45.yaml";

TEST(DemvRun, WritesEveryOutputWithTheContractColumns) {
  const fs::path out = fresh_dir("outputs");
  ASSERT_EQ(demv("run " + kCase + " --set time.steps=900 --out " + out.string()), 0);
  EXPECT_EQ(first_line(out / "trajectory.csv"), "step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz");
  EXPECT_EQ(first_line(out / "energy.csv"),
            "step,time,ke_trans,ke_rot,pe_grav,pe_normal,pe_tangential,coupling,diss_normal,diss_tangential,"
            "diss_friction,lost_at_separation,diss_rolling,pe_rolling,work_by_walls,total,residual");
  EXPECT_EQ(first_line(out / "contacts.csv"), "step,time,i,j,overlap,fn,ftx,fty,ftz,fex,fey,fez,lambda,state");
  const std::string summary = read(out / "summary.json");
  for (const char* key : {"\"case\"", "\"model\":\"proposed\"", "\"dt\"", "\"steps\":900", "\"wall_seconds\"",
                          "\"contacts\"", "\"start_time\"", "\"end_time\"", "\"max_overlap\"", "\"max_normal_force\"",
                          "\"energy\"", "\"E0\"", "\"max_abs_residual\"", "\"lost_at_separation\"", "\"diss_friction\"",
                          "\"coupling\"", "\"residual\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  // 17 significant digits: the initial x of particle 1 round-trips
  const std::string traj = read(out / "trajectory.csv");
  EXPECT_NE(traj.find("0,0,1,-0.00070810678118654754,"), std::string::npos);
  // a slip regime name appears among the contact states
  const std::string contacts = read(out / "contacts.csv");
  EXPECT_NE(contacts.find(",stick\n"), std::string::npos);
  EXPECT_NE(contacts.find(",slip_"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  fs::remove_all(out);
}

/// What `demv run` prints, stdout and stderr together.
std::string demv_output(const std::string& args) {
  const fs::path log = fresh_dir("printed");
  const std::string cmd = std::string(DEMV_BIN) + " " + args + " > " + log.string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string text = read(log);
  fs::remove(log);
  return text;
}

TEST(DemvRun, AtRestWithoutGravityTheResidualIsInJoules) {
  // E0 = 0: no scale to divide by; the line says so in joules instead of max|residual|/E0 = -nan
  const fs::path out = fresh_dir("at_rest");
  const std::string text = demv_output("run " + kCase + " --set particles.0.velocity=[0,0,0] --set " +
                                       "particles.1.velocity=[0,0,0] --set time.steps=10 --out " + out.string());
  EXPECT_NE(text.find("E0 = 0 J, max|residual| = 0.000e+00 J (E0 = 0), lost_at_separation = 0.000e+00 J"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  EXPECT_EQ(text.find("warning"), std::string::npos) << text;
  fs::remove_all(out);
}

TEST(DemvRun, AWallThatPassesAParticleIsAnErrorNamingBoth) {
  // a plane moving at 1000 m/s through a soft sphere: no silent pass-through
  const fs::path out = fresh_dir("passed");
  const fs::path log = fresh_dir("passed_log");
  const std::string cmd = std::string(DEMV_BIN) + " run " + DEMV_SOURCE_DIR + "/cases/approaching_wall_hooke.yaml" +
                          " --set walls.0.velocity=[0,0,1000] --out " + out.string() + " > " + log.string() + " 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  const std::string text = read(log);
  EXPECT_NE(text.find("particle 1 is behind moving wall 0 at step 3"), std::string::npos) << text;
  fs::remove(log);
  fs::remove_all(out);
}

TEST(DemvRun, BadInputWritesNothing) {
  const fs::path out = fresh_dir("bad");
  EXPECT_NE(demv("run " + kCase + " --set contact.restitution=2 --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(demv("run " + kCase + " --set contact.nonsense=1 --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out));
}

TEST(DemvRun, EnergyOffCompilesTheLedgerOut) {
  const fs::path out = fresh_dir("noledger");
  ASSERT_EQ(demv("run " + kCase + " --set output.energy=false --set time.steps=300 --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "energy.csv"));
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"energy\":null"), std::string::npos);
  EXPECT_EQ(summary.find("\"ledger\""), std::string::npos);
  fs::remove_all(out);
}

}  // namespace

namespace {

// output.contacts / output.trajectory: false leaves that file out, the others whole.
TEST(RunOutputs, ContactsAndTrajectoryCanBeSwitchedOff) {
  const fs::path dir = fresh_dir("switches");
  ASSERT_EQ(demv("run " + kCase + " --set output.contacts=false --set output.trajectory=false --out " + dir.string()),
            0);
  EXPECT_FALSE(fs::exists(dir / "contacts.csv"));
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / ".contacts.csv.partial"));
  EXPECT_TRUE(fs::exists(dir / "energy.csv"));
  EXPECT_NE(read(dir / "summary.json").find("\"energy\":{"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
