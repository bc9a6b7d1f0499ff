// Bad input: every case below is rejected with a message that names the file,
// the field and the valid range (cases/README.md), before anything runs.
#include <gtest/gtest.h>

#include <string>

#include "model/case/case_error.h"
#include "test_support.h"

namespace demv::testing {
namespace {

const std::string kGood = kTwoSphereCase + R"(walls:
  - {type: plane, point: [0, 0, -0.01], normal: [0, 0, 1], material: glass}
)";

std::string replaced(const std::string& from, const std::string& to) { return replaced_in(kGood, from, to); }

struct Bad {
  const char* label;
  std::string text;
  std::vector<std::string> overrides;
  std::vector<std::string> must_mention;  // file, field, range or valid names
};

void PrintTo(const Bad& b, std::ostream* os) { *os << b.label; }

class BadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(BadInput, IsRejectedWithAClearMessage) {
  const Bad& b = GetParam();
  try {
    parse_case(b.text, "cases/bad.yaml", b.overrides);
    FAIL() << b.label << ": accepted";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    // names the file, or the --set argument that set the field, and then the file
    bool names_a_set = false;
    for (const auto& o : b.overrides) names_a_set = names_a_set || msg.rfind("--set '" + o + "'", 0) == 0;
    if (names_a_set) {
      EXPECT_NE(msg.find("(case file cases/bad.yaml)"), std::string::npos) << msg;
    } else {
      EXPECT_EQ(msg.rfind("cases/bad.yaml", 0), 0u) << msg;
    }
    for (const auto& m : b.must_mention) EXPECT_NE(msg.find(m), std::string::npos) << "'" << m << "' not in: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        Bad{"missing_required", replaced("  glass: {youngs_modulus: 7.0e10, ", "  glass: {"), {},
            {"materials.glass.youngs_modulus", "missing", "(0, inf)"}},
        Bad{"unknown_field", replaced("friction: 0.3}", "friction: 0.3, fricton: 0.2}"), {},
            {"contact.fricton", "unknown field", "friction"}},
        Bad{"unknown_top_field", kGood + "outputs: {every: 2}\n", {}, {"outputs", "unknown field", "output"}},
        Bad{"zero_radius", replaced("radius: 1.0e-3, position: [-0.0011", "radius: 0, position: [-0.0011"), {},
            {"particles.0.radius", "(0, inf)"}},
        Bad{"negative_radius", replaced("radius: 1.0e-3, position: [0.0011", "radius: -1.0e-3, position: [0.0011"), {},
            {"particles.1.radius", "(0, inf)"}},
        Bad{"zero_density", replaced("density: 2500", "density: 0"), {}, {"materials.glass.density", "(0, inf)"}},
        Bad{"negative_modulus", replaced("youngs_modulus: 7.0e10", "youngs_modulus: -7.0e10"), {},
            {"materials.glass.youngs_modulus", "(0, inf)"}},
        Bad{"poisson_high", replaced("poisson_ratio: 0.25", "poisson_ratio: 0.5"), {},
            {"materials.glass.poisson_ratio", "(-1, 0.5)"}},
        Bad{"poisson_low", replaced("poisson_ratio: 0.25", "poisson_ratio: -1"), {},
            {"materials.glass.poisson_ratio", "(-1, 0.5)"}},
        Bad{"restitution_zero", replaced("restitution: 0.9", "restitution: 0"), {}, {"contact.restitution", "(0, 1]"}},
        Bad{"restitution_high", replaced("restitution: 0.9", "restitution: 1.5"), {}, {"contact.restitution", "(0, 1]"}},
        Bad{"negative_friction", replaced("friction: 0.3", "friction: -0.1"), {}, {"contact.friction", "[0, inf)"}},
        Bad{"unknown_model", replaced("tangential: proposed", "tangential: mindlin"), {},
            {"contact.tangential", "unknown model 'mindlin'", "proposed", "liggghts_history", "lammps_mindlin_force"}},
        Bad{"unknown_normal", replaced("normal: hertz", "normal: jkr"), {}, {"contact.normal", "hooke, hertz"}},
        Bad{"unknown_damping", kGood, {"contact.damping=tsuji2"}, {"contact.damping", "viscoelastic"}},
        Bad{"duplicate_ids", replaced("{id: 2,", "{id: 1,"), {}, {"particles.1.id", "duplicate"}},
        Bad{"rigid_not_a_bool", replaced("normal: [0, 0, 1], material: glass}", "normal: [0, 0, 1], material: glass, rigid: maybe}"), {},
            {"walls.0.rigid", "true or false"}},
        Bad{"zero_wall_normal", replaced("normal: [0, 0, 1]", "normal: [0, 0, 0]"), {}, {"walls.0.normal", "non-zero"}},
        Bad{"zero_dt", replaced("dt: 1.0e-7", "dt: 0"), {}, {"time.dt", "(0, inf)"}},
        Bad{"negative_dt", replaced("dt: 1.0e-7", "dt: -1.0e-7"), {}, {"time.dt", "(0, inf)"}},
        Bad{"initial_overlap", replaced("position: [0.0011, 0, 0]", "position: [0.0008, 0, 0]"), {},
            {"particles.1.position", "overlap", "of the smaller radius"}},
        Bad{"malformed_yaml", replaced("particles:\n", "particles: [\n"), {}, {"cases/bad.yaml:", "malformed YAML"}},
        Bad{"malformed_yaml_line", kGood + "output: {every: 1\n", {}, {"cases/bad.yaml:12", "malformed YAML"}},
        Bad{"unknown_set_key", kGood, {"contact.tangental=none"}, {"contact.tangental", "unknown key", "tangential"}},
        Bad{"unknown_set_section", kGood, {"contacts.normal=hooke"}, {"contacts", "unknown key"}},
        Bad{"set_index_out_of_range", kGood, {"particles.7.radius=1"}, {"particles.7.radius", "not an index"}},
        Bad{"set_bad_value", kGood, {"time.dt=abc"}, {"time.dt", "not a number"}},
        Bad{"hooke_without_kn", replaced("normal: hertz", "normal: hooke"), {}, {"contact.kn", "required"}},
        Bad{"unknown_rolling", replaced("friction: 0.3}", "friction: 0.3, rolling: sds}"), {},
            {"contact.rolling", "unknown", "none, cdt, epsd2"}},
        Bad{"rolling_without_coefficient", replaced("friction: 0.3}", "friction: 0.3, rolling: cdt}"), {},
            {"contact.rolling_friction", "required by rolling model 'cdt'", "[0, inf)"}},
        Bad{"negative_rolling_friction", replaced("friction: 0.3}", "friction: 0.3, rolling: epsd2, rolling_friction: -0.1}"),
            {}, {"contact.rolling_friction", "[0, inf)"}},
        Bad{"rolling_friction_without_model", replaced("friction: 0.3}", "friction: 0.3, rolling_friction: 0.1}"), {},
            {"contact.rolling_friction", "not read by rolling model 'none'", "rolling cdt, rolling epsd2"}},
        Bad{"lammps_damping_without_coefficient", kGood, {"contact.damping=viscoelastic"},
            {"contact.damping_coefficient", "required"}},
        Bad{"unknown_material", replaced("{id: 2, material: glass", "{id: 2, material: steel"), {},
            {"particles.1.material", "unknown material 'steel'"}},
        Bad{"both_duration_and_steps", replaced("steps: 10", "steps: 10, duration: 1e-6"), {},
            {"time", "exactly one of duration"}},
        Bad{"vector_of_two", replaced("position: [-0.0011, 0, 0]", "position: [-0.0011, 0]"), {},
            {"particles.0.position", "3 numbers"}},
        // each sub-model reads its own fields (model/case/contact_section.h)
        Bad{"kt_with_proposed", replaced("friction: 0.3", "friction: 0.3, kt: 1.0e4"), {},
            {"contact.kt", "not read by tangential model 'proposed'", "tangential lammps_linear_history"}},
        Bad{"kt_with_proposed_by_set", kGood, {"contact.kt=1.0e4"},
            {"contact.kt", "not read by tangential model 'proposed'", "tangential lammps_linear_history"}},
        Bad{"coulomb_check_with_liggghts_history", replaced("tangential: proposed", "tangential: liggghts_history, coulomb_check: total"), {},
            {"contact.coulomb_check", "not read by tangential model 'liggghts_history'", "tangential proposed"}},
        Bad{"friction_with_none", replaced("tangential: proposed", "tangential: none"), {},
            {"contact.friction", "not read by tangential model 'none'", "tangential proposed", "tangential lammps_mindlin"}},
        Bad{"kn_with_hertz", replaced("friction: 0.3", "friction: 0.3, kn: 1.0e5"), {},
            {"contact.kn", "not read by normal model 'hertz'", "normal hooke"}},
        Bad{"restitution_with_velocity_damping", replaced("friction: 0.3", "friction: 0.3, damping: velocity, damping_coefficient: 0.1"), {},
            {"contact.restitution", "not read by damping model 'velocity'", "damping liggghts"}},
        Bad{"friction_missing", replaced("friction: 0.3", "kt_over_kn: 1.0"), {},
            {"contact.friction", "required by tangential model 'proposed'", "[0, inf)"}}),
    [](const auto& param_info) { return std::string(param_info.param.label); });

TEST(GoodInput, AFieldOfTheFilesOwnModelIsIgnoredWhenASetChoosesAnother) {
  // a case written for lammps_linear_history (constant kt) run with another model: its kt is not read
  const std::string text = replaced("tangential: proposed", "tangential: lammps_linear_history, kt: 1.0e4");
  EXPECT_NO_THROW(parse_case(text, "cases/good.yaml"));
  const Case c = parse_case(text, "cases/good.yaml", {"contact.tangential=proposed"});
  EXPECT_EQ(c.contact.model.tangential, kind_of<ProposedTangential>);
  ASSERT_EQ(c.ignored_fields.size(), 1u);
  EXPECT_EQ(c.ignored_fields[0].first, "contact.kt");
  EXPECT_NE(c.ignored_fields[0].second.find("not read by tangential model 'proposed'"), std::string::npos);
  // the same field given by --set is checked
  EXPECT_THROW(parse_case(text, "cases/good.yaml", {"contact.tangential=proposed", "contact.kt=2.0e4"}), CaseError);
}

TEST(BadSet, TheErrorNamesTheSetArgument) {
  for (const std::string o : {"time.dt=abc", "time.dtx=1", "contact.tangential=foo", "contact.restitution=2"}) {
    try {
      parse_case(kGood, "cases/bad.yaml", {o});
      FAIL() << o << ": accepted";
    } catch (const CaseError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--set '" + o + "': ", 0), 0u) << e.what();
    }
  }
}

TEST(GoodInput, TheBaseCaseIsAccepted) {
  const Case c = parse_case(kGood, "cases/good.yaml");
  EXPECT_EQ(c.steps, 10);
  EXPECT_EQ(c.particles.size(), 2u);
  EXPECT_NEAR(c.walls[0].normal.norm(), 1.0, 1e-15);
}

TEST(GoodInput, ARigidWallTakesTheSphereAlone) {
  // MODEL.md §8.2: E* = E/(1 - nu^2), G* = E/(2 (2 - nu)(1 + nu)) of the sphere; a plain wall mixes both materials
  const Case plain = parse_case(kGood, "cases/good.yaml");
  EXPECT_FALSE(plain.walls[0].rigid);
  const Scene sp = make_scene(plain);
  EXPECT_TRUE(sp.rigid_wall_parameters.empty());
  const Case c = parse_case(kGood, "cases/good.yaml", {"walls.0.rigid=true"});
  ASSERT_TRUE(c.walls[0].rigid);
  const Scene s = make_scene(c);
  const PairParameters& p = s.wall_parameters(0, s.walls[0]);
  const double e = 7.0e10, nu = 0.25;
  EXPECT_NEAR(std::get<HertzElastic>(p.normal.elastic).youngs_eff, e / (1 - nu * nu), 1e-15 * e);
  EXPECT_NEAR(p.tangential.shear_eff, e / (2 * (2 - nu) * (1 + nu)), 1e-15 * e);
  EXPECT_NEAR(std::get<HertzElastic>(sp.wall_parameters(0, sp.walls[0]).normal.elastic).youngs_eff,
              e / (2 * (1 - nu * nu)), 1e-15 * e);
}

TEST(GoodInput, SetOverridesAnyField) {
  const Case c = parse_case(kGood, "cases/good.yaml",
                            {"contact.tangential=liggghts_history", "time.dt=2e-9", "particles.1.velocity=[0, 1, 0]",
                             "contact.limit_force=true", "output.every=5"});
  EXPECT_EQ(c.contact.model.tangential, kind_of<LiggghtsHistoryTangential>);
  EXPECT_EQ(c.dt, 2e-9);
  EXPECT_EQ(c.particles[1].velocity, Vec3(0, 1, 0));
  EXPECT_TRUE(c.contact.limit_force);
  EXPECT_EQ(c.output_every, 5);
  EXPECT_EQ(c.as_run["contact"]["tangential"].as<std::string>(), "liggghts_history");
}

}  // namespace
}  // namespace demv::testing
