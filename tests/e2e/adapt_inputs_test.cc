// What xstiff adapt reads and writes (issue 26): the compile work bounded as for `run`, an
// output that is none of the files read (by device and inode), no non-finite number written,
// every file through the safe reader.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <regex>

#include "adapt/adapt_inputs.h"
#include "common/errors.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

struct Timed {
  test::CliResult cli;
  double seconds;
};

Timed AdaptTimed(const fs::path& in, const fs::path& out, const std::string& flags = "") {
  const auto t0 = std::chrono::steady_clock::now();
  test::CliResult r = test::RunCliBounded("adapt " + in.string() + " " + out.string() + flags, 60);
  return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

// <size nkey="100000000"> took adapt to 6.2 GB and bad_alloc; a 300x300 <composite> past 100 s.
// Both are refused where they stand, as `run` refuses them, at once.
TEST(AdaptInputs, CompileWorkIsBoundedAsForRun) {
  const fs::path dir = test::TempDir("adapt_budget");
  const std::pair<const char*, const char*> cases[] = {
      {"<mujoco>\n<size nkey=\"100000000\"/>\n<worldbody><body><joint/><geom size=\"0.1\"/></body></worldbody>\n</mujoco>",
       R"(in\.xml:2:7: size nkey='100000000': asks for 1e\+08 entries; xstiff allows at most 1000)"},
      {"<mujoco>\n<worldbody>\n<composite type=\"grid\" count=\"300 300 1\" spacing=\"0.01\">\n"
       "<geom size=\"0.001\"/></composite>\n</worldbody>\n</mujoco>",
       R"(in\.xml:3:\d+: composite count='300 300 1': asks for 90000 bodies; xstiff allows at most 2000)"},
  };
  for (const auto& [xml, message] : cases) {
    test::WriteText(dir / "in.xml", xml);
    for (const char* flags : {"", " --no-meshes"}) {
      const Timed t = AdaptTimed(dir / "in.xml", dir / "out.xml", flags);
      EXPECT_EQ(t.cli.exit_code, 2) << xml << flags << "\n" << t.cli.output;
      EXPECT_TRUE(std::regex_search(t.cli.output, std::regex(message))) << t.cli.output;
      EXPECT_LT(t.seconds, 5) << "refused before any compile work";
      EXPECT_FALSE(fs::exists(dir / "out.xml"));
    }
  }
  // the same bound across included files: the bodies of the part count with the main file's
  std::string bodies = "<mujoco><worldbody>";
  for (int i = 0; i < 1200; ++i) bodies += "<body><geom size=\"0.1\"/></body>";
  bodies += "</worldbody></mujoco>";
  test::WriteText(dir / "part.xml", bodies);
  test::WriteText(dir / "main.xml", "<mujoco>\n<include file=\"part.xml\"/>\n<include file=\"part2.xml\"/>\n</mujoco>");
  test::WriteText(dir / "part2.xml", bodies);
  const Timed t = AdaptTimed(dir / "main.xml", dir / "out.xml");
  EXPECT_EQ(t.cli.exit_code, 2) << t.cli.output;
  EXPECT_TRUE(std::regex_search(t.cli.output, std::regex(R"(part2\.xml:1:\d+: the model has more than 2000 bodies)")))
      << t.cli.output;
}

// adapt MAIN.xml PART.xml, where MAIN includes PART, would have overwritten the included input.
// Refused for the file under any name: the same path spelled differently, a symlink, a hard link.
TEST(AdaptInputs, TheOutputIsNoneOfTheFilesRead) {
  const fs::path dir = test::TempDir("adapt_out_is_input");
  fs::create_directories(dir / "sub");
  const std::string part = "<mujoco>\n<worldbody><body><joint range=\"-1 1\"/><geom size=\"0.1\"/></body></worldbody>\n</mujoco>\n";
  test::WriteText(dir / "part.xml", part);
  test::WriteText(dir / "main.xml", "<mujoco>\n<include file=\"part.xml\"/>\n</mujoco>\n");
  fs::create_symlink(dir / "part.xml", dir / "link.xml");
  ASSERT_EQ(::link((dir / "part.xml").c_str(), (dir / "hard.xml").c_str()), 0);
  for (const fs::path& out : {dir / "part.xml", dir / "sub" / ".." / "part.xml", dir / "link.xml", dir / "hard.xml"}) {
    const test::CliResult r = test::RunCli("adapt " + (dir / "main.xml").string() + " " + out.string());
    EXPECT_EQ(r.exit_code, 2) << out << "\n" << r.output;
    EXPECT_NE(r.output.find("which adapt reads"), std::string::npos) << out << "\n" << r.output;
  }
  EXPECT_EQ(test::ReadText(dir / "part.xml"), part);
  EXPECT_TRUE(fs::is_symlink(dir / "link.xml"));
  // the main file itself, through a symlinked folder
  fs::create_directory_symlink(dir, dir / "sub" / "again");
  const test::CliResult main = test::RunCli("adapt " + (dir / "main.xml").string() + " " + (dir / "sub" / "again" / "main.xml").string());
  EXPECT_EQ(main.exit_code, 2) << main.output;
  EXPECT_EQ(test::ReadText(dir / "main.xml"), "<mujoco>\n<include file=\"part.xml\"/>\n</mujoco>\n");
  // a file of another content is fine
  const test::CliResult ok = test::RunCli("adapt " + (dir / "main.xml").string() + " " + (dir / "out.xml").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// With meshes, the mesh files are read too (through the safe reader) and are inputs as well.
TEST(AdaptInputs, MeshFilesAreReadSafelyAndAreNoOutput) {
  const fs::path dir = test::TempDir("adapt_mesh_inputs");
  const std::string obj = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  test::WriteText(dir / "link.obj", obj);
  test::WriteText(dir / "arm.xml", R"(<mujoco>
  <asset><mesh name="link" file="link.obj"/></asset>
  <worldbody><body><joint range="-1 1"/><geom type="mesh" mesh="link"/></body></worldbody>
</mujoco>)");
  test::CliResult r = test::RunCli("adapt " + (dir / "arm.xml").string() + " " + (dir / "link.obj").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("which adapt reads"), std::string::npos) << r.output;
  EXPECT_EQ(test::ReadText(dir / "link.obj"), obj);

  // a FIFO in place of the mesh: refused by the safe reader, never opened by MuJoCo (it would block)
  fs::remove(dir / "link.obj");
  ASSERT_EQ(::mkfifo((dir / "link.obj").c_str(), 0600), 0);
  r = test::RunCliBounded("adapt " + (dir / "arm.xml").string() + " " + (dir / "out.xml").string(), 20);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("FIFO"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--no-meshes"), std::string::npos) << r.output;

  // an included file that is a FIFO: the same
  ASSERT_EQ(::mkfifo((dir / "part.xml").c_str(), 0600), 0);
  test::WriteText(dir / "main.xml", "<mujoco>\n<include file=\"part.xml\"/>\n</mujoco>\n");
  r = test::RunCliBounded("adapt " + (dir / "main.xml").string() + " " + (dir / "out.xml").string(), 20);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(main\.xml:2: <include file="part\.xml">: .*FIFO)"))) << r.output;
}

// A NaN or infinite keyframe (or any number) would be written into a model `run` refuses: adapt
// refuses it, at its file, line and column, and writes nothing.
TEST(AdaptInputs, NonFiniteNumbersAreRefusedWhereTheyStand) {
  const fs::path dir = test::TempDir("adapt_non_finite");
  const std::pair<const char*, const char*> cases[] = {
      {"<key qpos=\"nan\"/>", R"(in\.xml:4:6: key qpos='nan': a number that is not finite)"},
      {"<key qpos=\"inf\"/>", R"(in\.xml:4:6: key qpos='inf': a number that is not finite)"},
      {"<key qvel=\"1e999\"/>", R"(in\.xml:4:6: key qvel='1e999': a number that is not finite)"},
      {"<key time=\"-Infinity\"/>", R"(in\.xml:4:6: key time='-Infinity': a number that is not finite)"},
  };
  for (const auto& [key, message] : cases) {
    test::WriteText(dir / "in.xml", std::string("<mujoco>\n<worldbody><body><joint/><geom size=\"0.1\"/></body></worldbody>\n"
                                                "<keyframe>\n") + key + "\n</keyframe>\n</mujoco>\n");
    const test::CliResult r = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "out.xml").string());
    EXPECT_EQ(r.exit_code, 2) << key << "\n" << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(message))) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.xml")) << key;
  }
  // a name is not a number
  test::WriteText(dir / "in.xml", std::string("<mujoco>\n<worldbody><body name=\"inf\"><joint name=\"nan\"/>"
                                              "<geom size=\"0.1\"/></body></worldbody>\n</mujoco>\n"));
  const test::CliResult named = test::RunCli("adapt " + (dir / "in.xml").string() + " " + (dir / "out.xml").string());
  EXPECT_EQ(named.exit_code, 0) << named.output;
}

// The same checks through the library, without the CLI.
TEST(AdaptInputs, AnOutputIsRefusedWhenItIsAFileReadUnderAnyName) {
  const fs::path dir = test::TempDir("adapt_inputs_unit");
  test::WriteText(dir / "model.xml", "<mujoco/>");
  test::WriteText(dir / "other.xml", "<mujoco/>");
  fs::remove(dir / "hard.xml");
  ASSERT_EQ(::link((dir / "model.xml").c_str(), (dir / "hard.xml").c_str()), 0);
  AdaptInputs inputs;
  inputs.ReadXml((dir / "model.xml").string(), "model file");
  EXPECT_THROW(inputs.RefuseAsOutput((dir / "hard.xml").string()), InputError);
  EXPECT_THROW(inputs.RefuseAsOutput((dir / "." / "model.xml").string()), InputError);
  EXPECT_NO_THROW(inputs.RefuseAsOutput((dir / "other.xml").string()));  // same bytes, another file
  EXPECT_NO_THROW(inputs.RefuseAsOutput((dir / "absent.xml").string()));
  EXPECT_NO_THROW(inputs.RefuseAsOutput(""));
}

TEST(AdaptInputs, TheBudgetCountsAcrossFiles) {
  const fs::path dir = test::TempDir("adapt_inputs_budget");
  std::string joints = "<mujoco><worldbody><body>";
  for (int i = 0; i < 300; ++i) joints += "<joint/>";
  joints += "</body></worldbody></mujoco>";
  test::WriteText(dir / "a.xml", joints);
  test::WriteText(dir / "b.xml", joints);
  AdaptInputs inputs;
  EXPECT_NO_THROW(inputs.ReadXml((dir / "a.xml").string(), "model file"));
  try {
    inputs.ReadXml((dir / "b.xml").string(), "included file");
    ADD_FAILURE() << "600 joints in two files passed the bound of 500";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.xml:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than 500 joints"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace xstiff
