// xstiff adapt on the published Menagerie arms (tests/menagerie/) and on small models that
// exercise each rule: the adapted model loads in MuJoCo 2.2.2 with the same inertias, joints and
// actuator force laws; what cannot be mapped is refused with its file, line and element.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>
#include <sys/stat.h>

#include <regex>

#include "adapt/mjcf_adapt.h"
#include "common/errors.h"
#include "model/model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

struct Arm {
  const char* folder;
  const char* file;
  int hinges;
};
const Arm kArms[] = {{"kuka_iiwa_14", "iiwa14", 7},
                     {"franka_emika_panda", "panda", 7},
                     {"kinova_gen3", "gen3", 7},
                     {"universal_robots_ur5e", "ur5e", 6}};

std::string Published(const Arm& arm) {
  return test::SourcePath(std::string("tests/menagerie/") + arm.folder + "/" + arm.file + ".xml");
}

TEST(Adapt, EveryPublishedArmLoadsWithoutMeshes) {
  for (const Arm& arm : kArms) {
    const fs::path out = test::TempDir(std::string("adapt_") + arm.file) / "adapted.xml";
    AdaptOptions options;
    options.no_meshes = true;
    options.out_path = out.string();
    const AdaptedModel adapted = AdaptMjcf(Published(arm), options);
    test::WriteText(out, adapted.xml);
    const ModelPtr m = LoadModel(out.string());
    EXPECT_EQ(m->nmesh, 0) << arm.file;
    int hinges = 0;
    for (int j = 0; j < m->njnt; ++j) hinges += m->jnt_type[j] == mjJNT_HINGE;
    EXPECT_EQ(hinges, arm.hinges) << arm.file;
    // every link keeps the mass its <inertial> states, and the display geoms add none: the
    // model's total mass is the sum of the published inertial masses
    const std::string text = test::ReadText(Published(arm));
    const std::regex inertial_mass(R"re(<inertial[^>]*\smass="([0-9.eE+-]+)")re");
    double stated = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), inertial_mass); it != std::sregex_iterator(); ++it) {
      stated += std::stod((*it)[1]);
    }
    double total = 0;
    for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
    EXPECT_GT(stated, 1) << arm.file;
    EXPECT_NEAR(total, stated, 1e-9 * stated) << arm.file;
  }
}

// The committed models/menagerie/*.xml are the tool's output, not hand edits.
TEST(Adapt, CommittedModelsAreExactlyWhatAdaptWrites) {
  for (const Arm& arm : kArms) {
    const fs::path dir = test::TempDir(std::string("adapt_cli_") + arm.file);
    const fs::path folder = test::SourcePath(std::string("tests/menagerie/") + arm.folder);
    const test::CliResult r = test::RunCli("adapt " + (folder / (std::string(arm.file) + ".xml")).string() + " " +
                                           (dir / "out.xml").string() + " --no-meshes");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string committed = test::ReadText(test::SourcePath(std::string("models/menagerie/") + arm.file + ".xml"));
    EXPECT_EQ(test::ReadText(dir / "out.xml"), committed)
        << arm.file << ": regenerate with (cd tests/menagerie/" << arm.folder << " && xstiff adapt " << arm.file
        << ".xml ../../../models/menagerie/" << arm.file << ".xml --no-meshes)";
  }
}

// Gen3's position servos (kp 2000, kv 100 from their default class) become general actuators
// with the same force law: gain·ctrl + bias·(1, q, q̇) = kp·ctrl − kp·q − kv·q̇.
TEST(Adapt, PositionServoWithKvKeepsItsForceLaw) {
  const fs::path out = test::TempDir("adapt_kv") / "gen3.xml";
  AdaptOptions options;
  options.no_meshes = true;
  options.out_path = out.string();
  test::WriteText(out, AdaptMjcf(Published(kArms[2]), options).xml);
  const ModelPtr m = LoadModel(out.string());
  ASSERT_EQ(m->nu, 7);
  for (int i = 0; i < m->nu; ++i) {
    const double kp = i < 4 ? 2000 : 500, kv = i < 4 ? 100 : 50;  // gen3.xml: large_ and small_actuator
    EXPECT_EQ(m->actuator_gaintype[i], mjGAIN_FIXED);
    EXPECT_EQ(m->actuator_biastype[i], mjBIAS_AFFINE);
    EXPECT_EQ(m->actuator_gainprm[i * mjNGAIN], kp);
    EXPECT_EQ(m->actuator_biasprm[i * mjNBIAS + 0], 0);
    EXPECT_EQ(m->actuator_biasprm[i * mjNBIAS + 1], -kp);
    EXPECT_EQ(m->actuator_biasprm[i * mjNBIAS + 2], -kv);
  }
  // autolimits made explicit: the ranged joints are limited, the others not
  EXPECT_TRUE(m->jnt_limited[1]);
  EXPECT_FALSE(m->jnt_limited[0]);
  EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
}

// With meshes: the asset folder is rewritten to stay right from the output's folder.
TEST(Adapt, MeshFolderFollowsTheOutputFile) {
  const fs::path dir = test::TempDir("adapt_meshes");
  fs::create_directories(dir / "robot" / "assets");
  fs::create_directories(dir / "elsewhere");
  // a tetrahedron as a Wavefront OBJ
  test::WriteText(dir / "robot" / "assets" / "link.obj",
                  "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  test::WriteText(dir / "robot" / "arm.xml", R"(<mujoco>
  <compiler meshdir="assets"/>
  <option integrator="implicitfast"/>
  <asset><mesh name="link" file="link.obj"/></asset>
  <worldbody><body><joint range="-1 1"/><geom type="mesh" mesh="link"/></body></worldbody>
</mujoco>)");
  const test::CliResult r = test::RunCli("adapt " + (dir / "robot" / "arm.xml").string() + " " +
                                         (dir / "elsewhere" / "arm.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("meshdir=\"../robot/assets\""), std::string::npos) << r.output;
  const ModelPtr m = LoadModel((dir / "elsewhere" / "arm.xml").string());
  EXPECT_EQ(m->nmesh, 1);
  EXPECT_TRUE(m->jnt_limited[0]);
}

// Each refusal names the file, the line and the element, and writes nothing.
TEST(Adapt, WhatCannotBeMappedIsRefusedWithItsElement) {
  const fs::path dir = test::TempDir("adapt_refuse");
  const std::pair<const char*, const char*> cases[] = {
      {"<mujoco>\n<compiler alignfree=\"true\"/>\n<worldbody/></mujoco>",
       R"(:2: <compiler>: cannot be adapted to MuJoCo 2\.2\.2: alignfree: changes free-body frames)"},
      {"<mujoco>\n<worldbody>\n<frame pos=\"0 0 1\"><body><joint/><geom size=\"0.1\"/></body></frame>\n</worldbody></mujoco>",
       R"(:3: <frame>: cannot be adapted to MuJoCo 2\.2\.2: <frame> is not in MuJoCo 2\.2\.2)"},
      {"<mujoco>\n<asset><mesh name=\"m\" file=\"m.stl\"/></asset>\n<worldbody>\n<body><joint/><geom type=\"mesh\" mesh=\"m\"/></body>\n"
       "</worldbody></mujoco>",
       R"(:4: <geom mesh="m">: cannot be adapted .*has no <inertial>)"},
      // a free body moves too: its mesh gives its inertia
      {"<mujoco>\n<asset><mesh name=\"m\" file=\"m.stl\"/></asset>\n<worldbody>\n<body><freejoint/>\n<geom mesh=\"m\"/></body>\n"
       "</worldbody></mujoco>",
       R"(:5: <geom mesh="m">: cannot be adapted .*has no <inertial>)"},
      {"<mujoco>\n<worldbody>\n<body><joint/><geom size=\"0.1\" shinyness=\"2\"/></body>\n</worldbody></mujoco>",
       R"(in\.xml:3: <geom> attribute 'shinyness': MuJoCo 2\.2\.2 does not know it and xstiff adapt has no rule)"},
      {"<mujoco>\n<include file=\"in.xml\"/>\n</mujoco>", R"(more than 64 included files)"},
      {"<robot name=\"urdf\"/>", R"(expected an MJCF file \(root element <mujoco>\))"},
      {"<mujoco><worldbody>", R"(:1: XML error)"},
  };
  int i = 0;
  for (const auto& [xml, message] : cases) {
    test::WriteText(dir / "in.xml", xml);
    const fs::path out = dir / ("out" + std::to_string(i++) + ".xml");
    const test::CliResult r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + out.string() + " --no-meshes");
    EXPECT_EQ(r.exit_code, 2) << xml << "\n" << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(message))) << xml << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << xml;
  }
}

// Menagerie's gravcomp="1" (Piper, ARX L5, Fanuc CRX-5iA, Rizon 4) stands in for the robot
// controller's gravity compensation: dropped, said so, and nothing else about the body changes.
TEST(Adapt, GravityCompensationIsDroppedAndSaidSo) {
  const fs::path dir = test::TempDir("adapt_gravcomp");
  test::WriteText(dir / "in.xml", R"(<mujoco>
  <worldbody>
    <body name="link" gravcomp="1">
      <inertial pos="0 0 0.1" mass="2" diaginertia="0.01 0.01 0.01"/>
      <joint name="j" axis="0 1 0" actuatorgravcomp="true"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.02" mass="0"/>
    </body>
  </worldbody>
</mujoco>)");
  const test::CliResult r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "out.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(":3: <body name=\"link\">: drop: gravcomp: gravity compensation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":5: <joint name=\"j\">: drop: actuatorgravcomp"), std::string::npos) << r.output;
  const ModelPtr m = LoadModel((dir / "out.xml").string());
  EXPECT_EQ(m->body_mass[1], 2);
  EXPECT_DOUBLE_EQ(m->body_ipos[3 * 1 + 2], 0.1);
}

// Without the mesh files, a mesh geom is lost only where it gives a moving body its inertia. A
// robot's base welded to the world (FR3, Rizon 4, Doosan M1013, SO-100, ARX L5) and massless
// mesh geoms (mass or density 0 from a default class) lose nothing: removed, not refused.
// A material keeps no reference to a removed texture, named or not.
TEST(Adapt, MeshesThatCarryNoMovingInertiaAreRemoved) {
  const fs::path dir = test::TempDir("adapt_static_base");
  test::WriteText(dir / "in.xml", R"(<mujoco>
  <default>
    <default class="collision"><geom type="mesh" mass="0"/></default>
    <default class="visual"><geom type="mesh" density="0"/></default>
  </default>
  <asset>
    <mesh name="base" file="base.stl"/><mesh name="link" file="link.stl"/>
    <texture type="2d" file="textures/black.png"/><material name="black" texture="black"/>
  </asset>
  <worldbody>
    <body name="base">
      <geom mesh="base"/>
      <body name="link" pos="0 0 0.3">
        <joint name="j" axis="0 1 0"/>
        <geom class="collision" mesh="link"/>
        <geom class="visual" mesh="link"/>
        <geom type="box" size="0.1 0.1 0.1" mass="3" material="black"/>
      </body>
    </body>
  </worldbody>
</mujoco>)");
  const test::CliResult r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "out.xml").string() +
                                         " --no-meshes");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("<body name=\"base\">: remove: 1 mesh geom(s) (the body is welded to the world"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("<body name=\"link\">: remove: 2 mesh geom(s) (massless"), std::string::npos) << r.output;
  // an unnamed texture is named by its file's stem (WidowX 250 s): its material lets go of it too
  EXPECT_NE(r.output.find("<material name=\"black\">: remove: texture=\"black\""), std::string::npos) << r.output;
  const ModelPtr m = LoadModel((dir / "out.xml").string());
  EXPECT_EQ(m->nmesh, 0);
  EXPECT_EQ(m->body_mass[1], 0);  // the base's display geom is massless too
  EXPECT_EQ(m->body_mass[2], 3);  // the link keeps exactly its box
}

// An <?xml?> declaration (onshape-to-robot's Dynamixel 2R) stays the first node: the header
// comment goes after it, and the file written is the one compiled.
TEST(Adapt, XmlDeclarationStaysFirstAndTheWrittenFileLoads) {
  const fs::path dir = test::TempDir("adapt_declaration");
  test::WriteText(dir / "in.xml", R"(<?xml version="1.0"?>
<!-- generated -->
<mujoco>
  <worldbody><body><joint range="-1 1"/><geom size="0.1"/></body></worldbody>
</mujoco>)");
  const test::CliResult r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "out.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = test::ReadText(dir / "out.xml");
  EXPECT_EQ(out.rfind("<?xml version=\"1.0\"?>", 0), 0u) << out;
  EXPECT_NE(out.find("Adapted for MuJoCo 2.2.2"), std::string::npos) << out;
  const ModelPtr m = LoadModel((dir / "out.xml").string());
  EXPECT_TRUE(m->jnt_limited[0]);
}

// 3.x sizing, integrator and actuator/sensor-history attributes 2.2.2 rejects: dropped, each said.
TEST(Adapt, NewerSizingAndHistoryAttributesAreDropped) {
  const fs::path dir = test::TempDir("adapt_newer");
  test::WriteText(dir / "in.xml", R"(<mujoco>
  <size memory="10M"/>
  <option><flag eulerdamp="disable"/></option>
  <worldbody><body><joint name="j"/><geom size="0.1"/></body></worldbody>
  <tendon><fixed name="t" actuatorfrcrange="-1 1"><joint joint="j" coef="1"/></fixed></tendon>
  <actuator><position joint="j" kp="1" nsample="2" interp="linear" delay="0.01"/></actuator>
  <sensor><jointpos joint="j" nsample="2"/></sensor>
</mujoco>)");
  const test::CliResult r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "out.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* said : {":2: <size>: drop: memory", ":3: <flag>: drop: eulerdamp", ":5: <fixed name=\"t\">: drop: actuatorfrcrange",
                           ":6: <position joint=\"j\">: drop: delay", ":7: <jointpos joint=\"j\">: drop: nsample"}) {
    EXPECT_NE(r.output.find(said), std::string::npos) << said << "\n" << r.output;
  }
  const ModelPtr m = LoadModel((dir / "out.xml").string());
  EXPECT_EQ(m->ntendon, 1);
  EXPECT_EQ(m->nu, 1);
  EXPECT_EQ(m->nsensor, 1);
}

TEST(Adapt, RefusesAFifoAndTheInputAsOutput) {
  const fs::path dir = test::TempDir("adapt_fifo");
  ASSERT_EQ(::mkfifo((dir / "pipe.xml").c_str(), 0600), 0);
  test::CliResult r = test::RunCli("adapt " + (dir / "pipe.xml").string() + " " + (dir / "out.xml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("FIFO"), std::string::npos) << r.output;
  test::WriteText(dir / "in.xml", "<mujoco/>");
  r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "in.xml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(test::ReadText(dir / "in.xml"), "<mujoco/>");
}

}  // namespace
}  // namespace xstiff
