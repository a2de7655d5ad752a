// LoadModel on hostile models: every file an MJCF brings in (includes, meshes, textures,
// height fields, skins) is read safely before MuJoCo sees it, with the paths resolved as
// MuJoCo 2.2.2 resolves them; the compiled model is checked for non-finite values and for
// joints xstiff can put a spring on. The attribute scanner alone: tests/unit/model/xml_scan_test.cc.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <regex>

#include "common/errors.h"
#include "model/mjcf_files.h"
#include "model/model.h"
#include "model/xml_scan.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// One hinge-jointed link with a site: the smallest model LoadModel accepts.
constexpr const char* kLink = R"(<body name="link1"><joint name="joint1"/><geom size="0.1" pos="0 0 -0.2"/><site name="ee" pos="0 0 -0.3"/></body>)";

std::string Model(const std::string& before_worldbody, const std::string& in_worldbody = kLink,
                  const std::string& after = "") {
  return "<mujoco>\n" + before_worldbody + "\n<worldbody>\n" + in_worldbody + "\n</worldbody>\n" + after + "</mujoco>\n";
}

// A binary STL tetrahedron scaled by `s` (m).
void WriteTetrahedron(const fs::path& path, float s = 0.1f) {
  const float v[4][3] = {{0, 0, 0}, {s, 0, 0}, {0, s, 0}, {0, 0, s}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string bytes(80, '\0');
  const uint32_t n = 4;
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    for (int i : f) bytes.append(reinterpret_cast<const char*>(v[i]), 12);
    bytes.append(2, '\0');
  }
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string LoadError(const std::string& path) {
  try {
    LoadModel(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string LoadError(const fs::path& path) { return LoadError(path.string()); }
std::string LoadError(const char* path) { return LoadError(std::string(path)); }

TEST(ModelFiles, IncludesAndMeshesLoadFromTheModelFolderAsMuJoCoResolvesThem) {
  const fs::path dir = test::TempDir("model_files_ok");
  fs::create_directories(dir / "parts");
  fs::create_directories(dir / "meshes");
  WriteTetrahedron(dir / "meshes" / "tet.stl");
  // a nested include is named from the main model's folder, not from the including file's
  test::WriteText(dir / "parts" / "arm.xml", "<mujoco><include file=\"parts/hand.xml\"/></mujoco>");
  test::WriteText(dir / "parts" / "hand.xml",
                  R"(<mujoco><worldbody><body name="hand" pos="1 0 0"><joint name="joint2"/>)"
                  R"(<geom type="mesh" mesh="tet"/></body></worldbody></mujoco>)");
  test::WriteText(dir / "robot.xml", Model(R"(<compiler meshdir="meshes"/><asset><mesh name="tet" file="tet.stl"/></asset>)",
                                           kLink, "<include file=\"parts/arm.xml\"/>\n"));
  const ModelPtr m = LoadModel((dir / "robot.xml").string());
  EXPECT_EQ(m->njnt, 2);
  EXPECT_EQ(m->nmesh, 1);

  const std::vector<MjcfFile> files = ReadMjcfFiles((dir / "robot.xml").string());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].path, (dir / "robot.xml").string());
  EXPECT_EQ(files[1].path, (dir / "parts/arm.xml").string());
  EXPECT_EQ(files[2].path, (dir / "parts/hand.xml").string());
  EXPECT_EQ(files[3].path, (dir / "meshes/tet.stl").string());
  EXPECT_EQ(files[3].reference, (dir / "robot.xml").string() + ":2:53: mesh file='tet.stl'");
}

TEST(ModelFiles, ANestedIncludeRelativeToItsOwnFolderIsNotFound) {
  const fs::path dir = test::TempDir("model_files_nested");
  fs::create_directories(dir / "parts");
  test::WriteText(dir / "parts" / "arm.xml", "<mujoco>\n  <include file=\"hand.xml\"/></mujoco>");
  test::WriteText(dir / "parts" / "hand.xml", "<mujoco/>");
  test::WriteText(dir / "robot.xml", Model("<include file=\"parts/arm.xml\"/>"));
  EXPECT_EQ(LoadError(dir / "robot.xml"), (dir / "parts/arm.xml").string() + ":2:12: include file='hand.xml': " +
                                              (dir / "hand.xml").string() + ": the included file does not exist");
}

TEST(ModelFiles, SameNamedFilesInTwoFoldersLoadTheirOwnBytes) {
  // MuJoCo's VFS keys files by name alone: these two go to MuJoCo from disk, after the checks
  const fs::path dir = test::TempDir("model_files_same_name");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  WriteTetrahedron(dir / "a" / "tet.stl", 0.1f);
  WriteTetrahedron(dir / "b" / "tet.stl", 0.3f);
  test::WriteText(dir / "m.xml", Model(R"(<asset><mesh name="small" file="a/tet.stl"/><mesh name="big" file="b/tet.stl"/></asset>)",
                                       R"(<body name="l"><joint name="j"/><geom type="mesh" mesh="small"/><geom type="mesh" mesh="big"/></body>)"));
  const ModelPtr m = LoadModel((dir / "m.xml").string());
  ASSERT_EQ(m->nmesh, 2);
  // vertex extents differ by the scale (MuJoCo centres meshes, so compare spans)
  auto span = [&](int mesh) {
    float lo = 1e9f, hi = -1e9f;
    for (int v = m->mesh_vertadr[mesh]; v < m->mesh_vertadr[mesh] + m->mesh_vertnum[mesh]; ++v) {
      lo = std::min(lo, m->mesh_vert[3 * v]);
      hi = std::max(hi, m->mesh_vert[3 * v]);
    }
    return hi - lo;
  };
  EXPECT_NEAR(span(1) / span(0), 3.0, 1e-4);
}

TEST(ModelFiles, RefusesAFifoOrADeviceAsTheModelFile) {
  const fs::path dir = test::TempDir("model_files_fifo");
  test::GuardedFifo fifo(dir / "model.xml");
  ASSERT_TRUE(fifo.ok());
  EXPECT_EQ(LoadError(fifo.path()), fifo.path() + ": the model file is a FIFO (named pipe); expected a regular file");
  EXPECT_EQ(LoadError("/dev/zero"), "/dev/zero: the model file is a character device; expected a regular file");
  EXPECT_EQ(LoadError(std::string("models/double_pendulum.xml\0.txt", 31)),
            "the model file path 'models/double_pendulum.xml\\0.txt' contains a NUL byte (at character 27); expected a file name");
}

// Every attribute that names a file, each pointing at a FIFO: refused with the file, line,
// column and attribute that named it. A regression would block in open(); the guard turns
// that into a wrong message.
TEST(ModelFiles, RefusesAFifoNamedByAnyFileAttribute) {
  const fs::path dir = test::TempDir("model_files_attributes");
  fs::create_directories(dir / "meshes");
  fs::create_directories(dir / "textures");
  test::GuardedFifo mesh_fifo(dir / "meshes" / "fifo");
  test::GuardedFifo texture_fifo(dir / "textures" / "fifo");
  test::GuardedFifo plain_fifo(dir / "fifo");
  ASSERT_TRUE(mesh_fifo.ok() && texture_fifo.ok() && plain_fifo.ok());
  const std::string compiler = R"(<compiler meshdir="meshes" texturedir="textures"/>)";
  struct Case {
    std::string name, before, expected;
  };
  const std::vector<Case> cases = {
      {"include", "<include file=\"fifo\"/>", ":2:10: include file='fifo': " + plain_fifo.path() + ": the included file is a FIFO"},
      {"mesh", compiler + "<asset><mesh name=\"m\" file=\"fifo\"/></asset>",
       ":2:73: mesh file='fifo': " + mesh_fifo.path() + ": the mesh file is a FIFO"},
      {"hfield", compiler + "<asset><hfield name=\"h\" size=\"1 1 1 1\" file=\"fifo\"/></asset>",
       ":2:90: hfield file='fifo': " + mesh_fifo.path() + ": the hfield file is a FIFO"},
      {"skin", compiler + "<asset><skin file=\"fifo\"/></asset>",
       ":2:64: skin file='fifo': " + mesh_fifo.path() + ": the skin file is a FIFO"},
      {"texture", compiler + "<asset><texture name=\"t\" type=\"2d\" file=\"fifo\"/></asset>",
       ":2:86: texture file='fifo': " + texture_fifo.path() + ": the texture file is a FIFO"},
      {"cube_face", compiler + "<asset><texture name=\"t\" type=\"cube\" fileright=\"fifo\"/></asset>",
       ":2:88: texture fileright='fifo': " + texture_fifo.path() + ": the texture file is a FIFO"},
      {"absolute", "<asset><mesh name=\"m\" file=\"" + plain_fifo.path() + "\"/></asset>",
       ":2:23: mesh file='" + plain_fifo.path() + "': " + plain_fifo.path() + ": the mesh file is a FIFO"},
      {"strippath", "<compiler meshdir=\"meshes\" strippath=\"true\"/><asset><mesh name=\"m\" file=\"x/y/fifo\"/></asset>",
       ":2:68: mesh file='x/y/fifo': " + mesh_fifo.path() + ": the mesh file is a FIFO"},
      // a character reference spells the name as MuJoCo (tinyxml2) reads it
      {"entity", "<include file=\"fi&#102;&#x6F;\"/>", ":2:10: include file='fifo': " + plain_fifo.path()},
      {"device", "<asset><hfield name=\"h\" size=\"1 1 1 1\" file=\"/dev/zero\"/></asset>",
       ":2:40: hfield file='/dev/zero': /dev/zero: the hfield file is a character device"},
  };
  for (const Case& c : cases) {
    const fs::path model = dir / (c.name + ".xml");
    test::WriteText(model, Model(c.before));
    const std::string error = LoadError(model);
    EXPECT_EQ(error.find(model.string() + c.expected), 0u) << c.name << "\n" << error;
  }
}

TEST(ModelFiles, AFileNamedOnlyInsideACommentIsNotOpened) {
  const fs::path dir = test::TempDir("model_files_comment");
  test::GuardedFifo fifo(dir / "fifo");
  ASSERT_TRUE(fifo.ok());
  test::WriteText(dir / "m.xml", Model("<!-- <include file=\"fifo\"/> --><![CDATA[ <include file=\"fifo\"/> ]]>"));
  EXPECT_EQ(LoadError(dir / "m.xml"), "");
}

TEST(ModelFiles, RefusesRepeatedIncludesHugeFilesAndBrokenMarkup) {
  const fs::path dir = test::TempDir("model_files_limits");
  test::WriteText(dir / "self.xml", Model("<include file=\"self.xml\"/>"));
  EXPECT_EQ(LoadError(dir / "self.xml"), (dir / "self.xml").string() + ":2:10: include file='self.xml': " +
                                             (dir / "self.xml").string() + " is already included (MuJoCo includes each file once)");

  // 17 MiB of comment in an included file: over the 16 MiB limit for one XML file
  test::WriteText(dir / "huge.xml", "<mujoco><!--" + std::string(17 << 20, 'x') + "--></mujoco>");
  test::WriteText(dir / "includes_huge.xml", Model("<include file=\"huge.xml\"/>"));
  EXPECT_TRUE(std::regex_search(LoadError(dir / "includes_huge.xml"),
                                std::regex(": the included file is 17825\\d+ bytes; the limit is 16 MiB$")))
      << LoadError(dir / "includes_huge.xml");

  test::WriteText(dir / "unterminated.xml", Model("<!-- no end"));
  EXPECT_EQ(LoadError(dir / "unterminated.xml"),
            (dir / "unterminated.xml").string() + ":2:1: cannot read the MJCF file: unterminated comment <!--");

  test::WriteText(dir / "nul.xml", std::string("<mujoco>\n <\0/mujoco>\n", 20));
  EXPECT_EQ(LoadError(dir / "nul.xml"), (dir / "nul.xml").string() + ":2:3: the model file contains a NUL byte; expected text");

  test::WriteText(dir / "empty_mesh.stl", "");
  test::WriteText(dir / "empty.xml", Model("<asset><mesh name=\"m\" file=\"empty_mesh.stl\"/></asset>"));
  EXPECT_EQ(LoadError(dir / "empty.xml"), (dir / "empty.xml").string() + ":2:23: mesh file='empty_mesh.stl': " +
                                              (dir / "empty_mesh.stl").string() + ": the mesh file is empty");
}

// Work MuJoCo's compiler would spend minutes or gigabytes on is refused before it starts.
TEST(ModelFiles, RefusesModelsThatAskTheCompilerForTooMuchWork) {
  const fs::path dir = test::TempDir("model_files_budget");
  std::string bodies;
  for (int i = 0; i < 2001; ++i) bodies += "<body pos=\"" + std::to_string(i) + " 0 0\"><geom size=\"0.1\"/></body>\n";
  struct Case {
    std::string name, xml, expected;
  };
  const std::vector<Case> cases = {
      {"bodies", Model("", std::string(kLink) + "\n" + bodies),
       ":2004:1: the model has more than 2000 bodies (MuJoCo's compiler would take seconds to minutes)"},
      {"nkey", Model(R"(<size nkey="100000000"/>)"), ":2:7: size nkey='100000000': asks for 1e+08 entries; xstiff allows at most 1000"},
      {"nstack", Model(R"(<size nstack="2000000000"/>)"), ":2:7: size nstack='2000000000': asks for 2e+09 entries"},
      {"composite", Model("", std::string(kLink) + R"(<composite type="grid" count="300 300 1" spacing="0.01"><geom size=".001"/></composite>)"),
       ":4:137: composite count='300 300 1': asks for 90000 bodies; xstiff allows at most 2000"},
      {"texture", Model(R"(<asset><texture name="t" builtin="checker" width="20000" height="20000"/></asset>)"),
       ":2:44: texture width × height asks for 4e+08 pixels; xstiff allows at most 1.67772e+07"},
  };
  for (const Case& c : cases) {
    test::WriteText(dir / (c.name + ".xml"), c.xml);
    // a NaN case provokes MuJoCo's warning on purpose: LoadModel captures it and refuses the
    // model (model/model.cc), and the test environment sees it pass by
    std::optional<test::ExpectMujocoWarning> nan_warning;
    if (c.name.rfind("nan_", 0) == 0) nan_warning.emplace("XML contains a 'NaN'");
    const std::string error = LoadError(dir / (c.name + ".xml"));
    EXPECT_EQ(error.find((dir / (c.name + ".xml")).string() + c.expected), 0u) << c.name << "\n" << error;
  }

  // a PNG header claiming 100000 x 100000 pixels (MuJoCo's decoder would allocate 40 GB)
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\x01\x86\xa0\x08\x02\0\0\0", 29);
  png += std::string(100, '\0');
  std::ofstream(dir / "bomb.png", std::ios::binary) << png;
  test::WriteText(dir / "png.xml", Model(R"(<asset><texture name="t" type="2d" file="bomb.png"/></asset>)"));
  EXPECT_EQ(LoadError(dir / "png.xml"), (dir / "png.xml").string() + ":2:36: texture file='bomb.png': " +
                                            (dir / "bomb.png").string() +
                                            ": the PNG is 100000 x 100000 pixels; xstiff allows at most 1.67772e+07");
}

// An OBJ that MuJoCo reads from disk (its name is shared) makes MuJoCo open its mtllib files:
// a FIFO there is refused too.
TEST(ModelFiles, RefusesAFifoAsTheMaterialLibraryOfAnObjReadFromDisk) {
  const fs::path dir = test::TempDir("model_files_obj");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  test::WriteText(dir / "a" / "shape.obj", "mtllib  fifo.mtl\n" + obj);
  test::WriteText(dir / "b" / "shape.obj", "# the other one\n" + obj);
  test::GuardedFifo fifo(dir / "a" / "fifo.mtl");
  ASSERT_TRUE(fifo.ok());
  test::WriteText(dir / "m.xml", Model(R"(<asset><mesh name="a" file="a/shape.obj"/><mesh name="b" file="b/shape.obj"/></asset>)"));
  EXPECT_EQ(LoadError(dir / "m.xml"), (dir / "m.xml").string() + ":2:23: mesh file='a/shape.obj': " +
                                          (dir / "a/shape.obj").string() + ": mtllib fifo.mtl: " + fifo.path() +
                                          ": the material file is a FIFO (named pipe); expected a regular file");
  // with a name of its own the OBJ goes to MuJoCo in memory, and MuJoCo opens no mtllib
  test::WriteText(dir / "one.xml", Model(R"(<asset><mesh name="a" file="a/shape.obj"/></asset>)"));
  EXPECT_EQ(LoadError(dir / "one.xml"), "");
}

TEST(ModelValidation, RefusesNonFiniteValuesNamingTheElement) {
  const fs::path dir = test::TempDir("model_nonfinite");
  struct Case {
    std::string name, xml, expected;
  };
  // Inf compiles into the model and is found there, by element; MuJoCo warns about a NaN in
  // the XML (and drops one in a vector's first slot), so a NaN is found in the XML, by line
  const std::string nan = "a NaN number; xstiff needs finite model values";
  const std::vector<Case> cases = {
      {"inf_site", Model("", R"(<body name="l"><joint name="j"/><geom size="0.1"/><site name="ee" pos="0 inf 0"/></body>)"),
       ": site 'ee' has a non-finite position (site_pos[0][1] = inf); xstiff needs finite model values"},
      {"inf_mass", Model("", R"(<body name="l"><joint name="j"/><geom size="0.1"/><inertial pos="0 0 0" mass="inf" diaginertia="1 1 1"/></body>)"),
       ": body 'l' has a non-finite mass (body_mass[1] = inf)"},
      {"inf_body", Model("", R"(<body name="l" pos="-inf 0 0"><joint name="j"/><geom size="0.1"/></body>)"),
       ": body 'l' has a non-finite position (body_pos[1][0] = -inf)"},
      {"inf_damping", Model("", R"(<body name="l"><joint name="j" damping="inf"/><geom size="0.1"/></body>)"),
       ": joint 'j' has a non-finite damping (dof_damping[0] = inf)"},
      {"inf_gravity", Model(R"(<option gravity="0 0 -inf"/>)"), ": option gravity is non-finite (-inf)"},
      {"inf_numeric", Model(R"(<custom><numeric name="k" data="1 inf"/></custom>)"),
       ": the model's numeric_data has a non-finite value (numeric_data[1] = inf)"},
      {"nan_site", Model("", R"(<body name="l"><joint name="j"/><geom size="0.1"/><site name="ee" pos="nan 0 0"/></body>)"),
       ":4:67: site pos='nan 0 0': " + nan},
      {"nan_mass", Model("", R"(<body name="nan"><joint name="j"/><geom size="0.1" mass="NaN"/></body>)"),
       ":4:52: geom mass='NaN': " + nan},
      {"nan_gravity", Model(R"(<option gravity="0 0 nan"/>)"), ":2:9: option gravity='0 0 nan': " + nan},
  };
  for (const Case& c : cases) {
    test::WriteText(dir / (c.name + ".xml"), c.xml);
    // a NaN case provokes MuJoCo's warning on purpose: LoadModel captures it and refuses the
    // model (model/model.cc), and the test environment sees it pass by
    std::optional<test::ExpectMujocoWarning> nan_warning;
    if (c.name.rfind("nan_", 0) == 0) nan_warning.emplace("XML contains a 'NaN'");
    const std::string error = LoadError(dir / (c.name + ".xml"));
    EXPECT_EQ(error.find((dir / (c.name + ".xml")).string() + c.expected), 0u) << c.name << "\n" << error;
  }
}

TEST(ModelValidation, RefusesModelsWithoutAHingeOrSlideJointAndWithFreeOrBallJoints) {
  const fs::path dir = test::TempDir("model_joints");
  test::WriteText(dir / "none.xml", R"(<mujoco><worldbody><body><geom size="0.1"/><site name="ee"/></body></worldbody></mujoco>)");
  EXPECT_EQ(LoadError(dir / "none.xml"),
            (dir / "none.xml").string() + ": the model has no hinge or slide joint: xstiff needs at least one elastic joint");
  test::WriteText(dir / "free.xml", Model("", std::string(kLink) + R"(<body name="ball"><freejoint name="fly"/><geom size="0.1"/></body>)"));
  EXPECT_EQ(LoadError(dir / "free.xml"), (dir / "free.xml").string() +
                                             ": joint 'fly' is a free joint; xstiff supports hinge and slide joints only "
                                             "(a stiffness acts on scalar joint angles)");
  test::WriteText(dir / "ball.xml", Model("", R"(<body name="l"><joint name="j" type="ball"/><geom size="0.1"/></body>)"));
  EXPECT_EQ(LoadError(dir / "ball.xml").find((dir / "ball.xml").string() + ": joint 'j' is a ball joint"), 0u);
  test::WriteText(dir / "slide.xml", Model("", R"(<body name="l"><joint name="j" type="slide"/><geom size="0.1"/></body>)"));
  EXPECT_EQ(LoadError(dir / "slide.xml"), "");
}

}  // namespace
}  // namespace xstiff
