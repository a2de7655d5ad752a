// Every read goes through common/input_file with its bounds (issue 26, class 1): an `<include`
// that MuJoCo never sees (inside a processing instruction, an attribute value, a comment) names
// a FIFO or an 8 GiB sparse file; neither `run` nor `--resume` opens it, hangs or grows, and the
// resume hash is of exactly the bytes compiled (output/provenance.h InputsHash).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>

#include "hostile_outputs.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

class HiddenInclude : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "model");
    test::WriteText(dir_ / "model" / "body.xml", test::ReadText(test::SourcePath("models/double_pendulum.xml")));
    fifo_ = std::make_unique<test::GuardedFifo>(dir_ / "model" / "fifo.xml", 30);
    ASSERT_TRUE(fifo_->ok());
    // 8 GiB, all a hole: reading it whole would take the memory the issue saw
    test::WriteText(dir_ / "model" / "huge.xml", "");
    fs::resize_file(dir_ / "model" / "huge.xml", std::uintmax_t{8} << 30);
  }
  // `run` then `--resume` of a scenario on model/main.xml with `main`, each bounded, timed
  void RunAndResume(const std::string& main) {
    test::WriteText(dir_ / "model" / "main.xml", main);
    test::WriteText(dir_ / "s.yaml", "model: model/main.xml\nduration: 0.2\ninitial: {q: [0.3, -0.2]}\n"
                                     "stiffness: {law: diagonal, k: [20, 20]}\n");
    const std::string args = "batch " + (dir_ / "s.yaml").string() + " --jobs 1 --out " + (dir_ / "out").string();
    for (const std::string& flags : {std::string(), std::string(" --resume")}) {
      const auto t0 = std::chrono::steady_clock::now();
      const test::CliResult r = test::RunCliBounded(args + flags, 25);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      EXPECT_EQ(r.exit_code, 0) << flags << ": " << r.output;
      EXPECT_LT(seconds, 15) << flags;
      EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
    }
    EXPECT_EQ(test::SummaryStatuses(dir_ / "out").at("s/default"), "skipped");  // the hash the same both times
  }
  fs::path dir_;
  std::unique_ptr<test::GuardedFifo> fifo_;
};

TEST_F(HiddenInclude, InsideAProcessingInstruction) {
  // before the root: tinyxml2, MuJoCo's parser, takes a processing instruction inside an element
  // for a misplaced declaration and refuses the file (exit 2 at once, which is fine too)
  RunAndResume("<?xml version=\"1.0\"?>\n<?xstiff <include file=\"fifo.xml\"/> <include file=\"huge.xml\"/> ?>\n"
               "<mujoco model=\"p\">\n  <include file=\"body.xml\"/>\n</mujoco>\n");
}

TEST_F(HiddenInclude, InsideAnAttributeValue) {
  RunAndResume("<mujoco model=\"p &lt;include file=&quot;huge.xml&quot;/&gt;\">\n  <include file=\"body.xml\"/>\n"
               "  <custom><text name=\"note\" data='&lt;include file=\"fifo.xml\"/&gt;'/></custom>\n</mujoco>\n");
}

TEST_F(HiddenInclude, InsideARawAttributeValue) {
  RunAndResume("<mujoco model=\"p <include file='huge.xml'/> <include file='fifo.xml'/>\">\n"
               "  <include file=\"body.xml\"/>\n</mujoco>\n");
}

TEST_F(HiddenInclude, InsideACommentOrCdata) {
  RunAndResume("<mujoco model=\"p\">\n  <!-- <include file=\"fifo.xml\"/> -->\n  <include file=\"body.xml\"/>\n"
               "  <!-- <include file=\"huge.xml\"/> -->\n</mujoco>\n");
}

// the included file itself a FIFO or the sparse file: refused at once, exit 2, named
TEST_F(HiddenInclude, AReachableIncludeOfAFifoOrHugeFileIsRefusedAtOnce) {
  for (const std::string name : {"fifo.xml", "huge.xml"}) {
    test::WriteText(dir_ / "model" / "main.xml", "<mujoco model=\"p\">\n  <include file=\"" + name + "\"/>\n</mujoco>\n");
    test::WriteText(dir_ / "s.yaml", "model: model/main.xml\nduration: 0.2\nstiffness: {law: diagonal, k: [20, 20]}\n");
    const auto t0 = std::chrono::steady_clock::now();
    const test::CliResult r = test::RunCliBounded("run " + (dir_ / "s.yaml").string() + " --out " + (dir_ / "out").string(), 25);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5);
  }
}

}  // namespace
}  // namespace xstiff
