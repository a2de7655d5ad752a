// lib/output/provenance: the hashes `batch --resume` keys a run on.
#include "output/provenance.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

TEST(Provenance, InputsHashFollowsTheToolVersionAndEveryModelFile) {
  const fs::path dir = test::TempDir("inputs_hash");
  test::WriteText(dir / "main.xml", R"(<mujoco><include file="part.xml"/></mujoco>)");
  test::WriteText(dir / "part.xml", R"(<mujoco><option timestep="0.002"/></mujoco>)");
  Scenario s;
  s.model = (dir / "main.xml").string();
  const std::string first = InputsHash(s);
  EXPECT_EQ(first.size(), 16u);
  EXPECT_EQ(InputsHash(s), first);                   // nothing but the inputs: the same again
  EXPECT_EQ(InputsHash(s, XSTIFF_VERSION), first);   // the default is the built tool's version
  EXPECT_NE(InputsHash(s, "0.0.0-other"), first);

  test::WriteText(dir / "part.xml", R"(<mujoco><option timestep="0.001"/></mujoco>)");
  const std::string edited = InputsHash(s);
  EXPECT_NE(edited, first);

  fs::remove(dir / "part.xml");
  EXPECT_NE(InputsHash(s), edited);  // missing counts, differently from any content
  test::WriteText(dir / "part.xml", "");
  EXPECT_NE(InputsHash(s), edited);

  // the resolved scenario is the other hash; the inputs hash does not see it
  Scenario other = s;
  other.duration = 3;
  EXPECT_EQ(InputsHash(other), InputsHash(s));
  EXPECT_NE(ResolvedHash(other), ResolvedHash(s));
}

}  // namespace
}  // namespace xstiff
