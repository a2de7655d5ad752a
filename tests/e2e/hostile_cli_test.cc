// Hostile input through the xstiff binary (issue 12): models that are FIFOs or devices or bring
// one in, models with NaN values or no joints, and command lines a tired user types. Each
// exits 2 with a message naming the file (and the flag), and writes nothing. Every case runs
// under RunCliBounded: if a fix regressed into a hang, the case fails with exit code 124.
#include <gtest/gtest.h>

#include "stiffness/law_registry.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

size_t CountEntries(const fs::path& root) {
  if (!fs::exists(root)) return 0;
  size_t n = 0;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) ++n;
  return n;
}

void ExpectRefused(const test::CliResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected: " << message << "\ngot: " << r.output;
}

std::string Scenario(const std::string& model, const std::string& law = "{law: diagonal, k: 50}") {
  return "model: " + model + "\nduration: 0.2\nstiffness: " + law + "\n";
}

TEST(HostileCli, RunOfAScenarioWhoseModelIsAFifoOrADeviceExits2AndWritesNothing) {
  const fs::path dir = test::TempDir("hostile_fifo_model");
  test::GuardedFifo fifo(dir / "model.xml");
  ASSERT_TRUE(fifo.ok());
  test::WriteText(dir / "fifo.yaml", Scenario(fifo.path()));
  test::WriteText(dir / "zero.yaml", Scenario("/dev/zero"));
  const fs::path out = dir / "out";
  ExpectRefused(test::RunCliBounded("run " + (dir / "fifo.yaml").string() + " --out " + out.string()),
                (dir / "fifo.yaml").string() + ":1:8: model: " + fifo.path() +
                    ": the model file is a FIFO (named pipe); expected a regular file");
  ExpectRefused(test::RunCliBounded("run " + (dir / "zero.yaml").string() + " --out " + out.string()),
                (dir / "zero.yaml").string() + ":1:8: model: /dev/zero: the model file is a character device");
  EXPECT_EQ(CountEntries(out), 0u);
}

// a NUL would cut the path short at the system call: "models/double_pendulum.xml\0.txt"
// must not load models/double_pendulum.xml
TEST(HostileCli, AModelPathWithANulByteIsRefused) {
  const fs::path dir = test::TempDir("hostile_nul_path");
  test::WriteText(dir / "s.yaml", "model: \"" + test::SourcePath("models/double_pendulum.xml") +
                                      "\\0.txt\"\nduration: 0.2\nstiffness: {law: none}\n");
  ExpectRefused(test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string()),
                ":1:8: model: the model file path '" + test::SourcePath("models/double_pendulum.xml") +
                    "\\0.txt' contains a NUL byte");
  EXPECT_EQ(CountEntries(dir / "out"), 0u);
}

TEST(HostileCli, RunOfAModelThatIncludesAFifoExits2AndWritesNothing) {
  const fs::path dir = test::TempDir("hostile_include_fifo");
  test::GuardedFifo fifo(dir / "part.xml");
  ASSERT_TRUE(fifo.ok());
  test::WriteText(dir / "m.xml", "<mujoco>\n<include file=\"part.xml\"/>\n</mujoco>\n");
  test::WriteText(dir / "s.yaml", Scenario((dir / "m.xml").string()));
  const fs::path out = dir / "out";
  ExpectRefused(test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + out.string()),
                (dir / "m.xml").string() + ":2:10: include file='part.xml': " + fifo.path() + ": the included file is a FIFO");
  EXPECT_EQ(CountEntries(out), 0u);
}

// The crash of issue 12: no joints SIGSEGV'd with diagonal and scaled_inertia, and wrote 3
// files with law none. Now the model is refused at load, for every law.
TEST(HostileCli, ModelsWithoutJointsOrWithNonFiniteValuesExit2AndWriteNothing) {
  const fs::path dir = test::TempDir("hostile_no_joints");
  test::WriteText(dir / "none.xml", R"(<mujoco><worldbody><body><geom size="0.1"/><site name="ee"/></body></worldbody></mujoco>)");
  test::WriteText(dir / "nan.xml", R"(<mujoco><worldbody><body name="l" pos="0 0 nan"><joint name="j"/><geom size="0.1"/>)"
                                   R"(<site name="ee"/></body></worldbody></mujoco>)");
  test::WriteText(dir / "inf.xml", R"(<mujoco><worldbody><body name="l"><joint name="j"/><geom size="0.1"/>)"
                                   R"(<site name="ee" pos="0 inf 0"/></body></worldbody></mujoco>)");
  const fs::path out = dir / "out";
  for (const std::string law : {"{law: diagonal, k: 50}", "{law: scaled_inertia, lambda: 50}", "{law: none}"}) {
    test::WriteText(dir / "s.yaml", Scenario((dir / "none.xml").string(), law));
    ExpectRefused(test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + out.string()),
                  (dir / "none.xml").string() + ": the model has no hinge or slide joint: xstiff needs at least one elastic joint");
    test::WriteText(dir / "s.yaml", Scenario((dir / "nan.xml").string(), law));
    ExpectRefused(test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + out.string()),
                  (dir / "nan.xml").string() + ":1:35: body pos='0 0 nan': a NaN number; xstiff needs finite model values");
    test::WriteText(dir / "s.yaml", Scenario((dir / "inf.xml").string(), law));
    ExpectRefused(test::RunCliBounded("run " + (dir / "s.yaml").string() + " --out " + out.string()),
                  (dir / "inf.xml").string() + ": site 'ee' has a non-finite position (site_pos[0][1] = inf)");
  }
  EXPECT_EQ(CountEntries(out), 0u);
}

TEST(HostileCli, ModesNamesTheModelFileAndTheFlag) {
  const fs::path dir = test::TempDir("hostile_modes");
  test::GuardedFifo fifo(dir / "fifo.xml");
  ASSERT_TRUE(fifo.ok());
  test::WriteText(dir / "none.xml", R"(<mujoco><worldbody><body><geom size="0.1"/><site name="ee"/></body></worldbody></mujoco>)");
  const std::string pendulum = test::SourcePath("models/double_pendulum.xml");
  ExpectRefused(test::RunCliBounded("modes " + fifo.path() + " --stiffness none"),
                "error: " + fifo.path() + ": the model file is a FIFO (named pipe); expected a regular file");
  ExpectRefused(test::RunCliBounded("modes /dev/zero --stiffness none"),
                "error: /dev/zero: the model file is a character device");
  for (const std::string law : {"diagonal --k 5", "scaled_inertia --lambda 5", "none"}) {
    ExpectRefused(test::RunCliBounded("modes " + (dir / "none.xml").string() + " --stiffness " + law),
                  "error: " + (dir / "none.xml").string() + ": the model has no hinge or slide joint");
  }
  ExpectRefused(test::RunCliBounded("modes " + pendulum + " --stiffness diagonal"),
                "error: modes " + pendulum + ": --k: the diagonal law needs k (N·m/rad)");
  ExpectRefused(test::RunCliBounded("modes " + pendulum + " --stiffness diagonal --k 1,2,3"),
                "error: modes " + pendulum + ": --k: expected one value or one per joint (2), got 3");
  ExpectRefused(test::RunCliBounded("modes " + pendulum + " --stiffness scaled_inertia"),
                "error: modes " + pendulum + ": --lambda: the scaled_inertia law needs lambda > 0 (1/s²)");
  ExpectRefused(test::RunCliBounded("modes " + pendulum + " --stiffness springy"),
                "error: modes " + pendulum + ": --stiffness: expected " + LawNames() + ", got 'springy'");
  ExpectRefused(test::RunCliBounded("modes " + pendulum + " --stiffness scaled_inertia --lambda 50 --at 1"),
                "error: modes " + pendulum + ": --at: expected 2 values, got 1");
}

TEST(HostileCli, AnUnknownVerbIsNamedWithTheVerbsThatExist) {
  ExpectRefused(test::RunCliBounded("frobnicate"),
                "error: unknown command 'frobnicate'; expected one of: run, check, batch, merge, report, modes, bench");
  ExpectRefused(test::RunCliBounded(""), "error: no command given; expected one of: run, check,");
  EXPECT_EQ(test::RunCliBounded("--version").exit_code, 0);
}

// Output paths are checked before anything runs: an empty --out (the working folder), a file,
// a device, a FIFO or a dangling symlink under the --out name, or as adapt's OUT, is refused
// with exit 2, and nothing is written, neither there nor in the working folder.
TEST(HostileCli, OutputPathsThatCannotBeAFolderOrAFileAreRefusedBeforeAnyRun) {
  const fs::path dir = test::TempDir("hostile_out_paths");
  const fs::path cwd = dir / "cwd";
  fs::create_directories(cwd);
  test::WriteText(dir / "s.yaml", Scenario(test::SourcePath("models/double_pendulum.xml")));
  test::WriteText(dir / "a_file", "keep\n");
  fs::create_symlink(dir / "nowhere", dir / "dangling");
  test::GuardedFifo fifo(dir / "fifo");
  ASSERT_TRUE(fifo.ok());
  const std::string scenario = (dir / "s.yaml").string();
  auto in_cwd = [&](const std::string& args) {
    return test::RunShell("cd " + cwd.string() + " && timeout -k 5 60 " + std::string(XSTIFF_CLI) + " " + args +
                          " 2>&1 </dev/null");
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"''", "--out: an empty path would write into the working folder"},
      {(dir / "a_file").string(), "a_file is a regular file; expected a folder"},
      {"/dev/null", "--out: /dev/null is a device; expected a folder"},
      {fifo.path(), "fifo is a FIFO (named pipe); expected a folder"},
      {(dir / "dangling").string(), "dangling is a symlink to nothing; expected a folder"}};
  for (const auto& [out, message] : cases) {
    for (const std::string verb : {"run", "check", "batch"}) {
      ExpectRefused(in_cwd(verb + " " + scenario + " --out " + out), message);
    }
    ExpectRefused(in_cwd("merge " + scenario + " --shards " + dir.string() + " --out " + out), message);
  }
  ExpectRefused(in_cwd("report " + (dir / "a_file").string()), "a_file is a regular file; expected a folder");
  ExpectRefused(in_cwd("merge " + scenario + " --out o --shards " + fifo.path()), "--shards: ");
  ExpectRefused(in_cwd("adapt " + test::SourcePath("models/double_pendulum.xml") + " /dev/null"),
                "/dev/null is a device; expected a regular file to write (it is not replaced)");
  ExpectRefused(in_cwd("adapt " + test::SourcePath("models/double_pendulum.xml") + " " + fifo.path()),
                "is a FIFO (named pipe); expected a regular file to write");
  EXPECT_EQ(CountEntries(cwd), 0u);
  EXPECT_EQ(test::ReadText(dir / "a_file"), "keep\n");
  EXPECT_TRUE(fs::is_symlink(dir / "dangling"));
  struct stat null_device {};
  ASSERT_EQ(::stat("/dev/null", &null_device), 0);
  EXPECT_TRUE(S_ISCHR(null_device.st_mode));
}

// Two files of one scenario name (the same `name:`, the same stem in two folders, or one file
// given twice) would write one output folder: refused before anything runs, naming both.
TEST(HostileCli, TwoScenarioFilesOfOneNameAreRefusedNamingBoth) {
  const fs::path dir = test::TempDir("hostile_same_name");
  fs::create_directories(dir / "other");
  const std::string body = Scenario(test::SourcePath("models/double_pendulum.xml"));
  test::WriteText(dir / "a.yaml", "name: same\n" + body);
  test::WriteText(dir / "b.yaml", "name: same\n" + body);
  test::WriteText(dir / "p.yaml", body);
  test::WriteText(dir / "other" / "p.yaml", body);
  const fs::path out = dir / "out";
  for (const std::string verb : {"run", "check", "batch"}) {
    ExpectRefused(test::RunCliBounded(verb + " " + (dir / "a.yaml").string() + " " + (dir / "b.yaml").string() +
                                      " --out " + out.string()),
                  (dir / "a.yaml").string() + " and " + (dir / "b.yaml").string() + " both name their scenario 'same'");
  }
  ExpectRefused(test::RunCliBounded("batch " + (dir / "p.yaml").string() + " " + (dir / "other" / "p.yaml").string() +
                                    " --out " + out.string()),
                "both name their scenario 'p'");
  ExpectRefused(test::RunCliBounded("run " + (dir / "p.yaml").string() + " " + (dir / "p.yaml").string() + " --out " +
                                    out.string()),
                "both name their scenario 'p'");
  EXPECT_FALSE(fs::exists(out));
}

TEST(HostileCli, OutOfRangeCountsPrintTheRangeNotAThreeHundredDigitNumber) {
  const std::string scenario = test::SourcePath("scenarios/fig02_free_oscillation.yaml");
  const std::string batch_out = (test::TempDir("hostile_cli_jobs") / "out").string();
  for (const std::string jobs : {"-1", "99999999999999999999999", "1e9", "two"}) {
    for (const std::string& verb : std::vector<std::string>{"run", "check", "batch --out " + batch_out}) {
      const test::CliResult r = test::RunCliBounded(verb + " " + scenario + " --jobs " + jobs);
      ExpectRefused(r, "--jobs: Value " + jobs + " not in range 0 to 1024");
      EXPECT_LT(r.output.size(), 200u) << r.output;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(batch_out));
  ExpectRefused(test::RunCliBounded("bench --steps 0"), "--steps: Value 0 not in range 1 to 100000000");
  ExpectRefused(test::RunCliBounded("bench --load -3"), "--load: Value -3 not in range 1 to 1000000");
}

}  // namespace
}  // namespace xstiff
