// lib/output/provenance: the hashes `batch --resume` keys a run on.
#include "output/provenance.h"

#include <gtest/gtest.h>

#include "scenario/scenario_model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

TEST(Provenance, InputsHashFollowsTheToolVersionAndEveryModelFile) {
  const fs::path dir = test::TempDir("inputs_hash");
  test::WriteText(dir / "main.xml", R"(<mujoco><include file="part.xml"/>
  <worldbody><body><joint name="j" type="hinge"/><geom size="0.1" mass="1"/></body></worldbody></mujoco>)");
  test::WriteText(dir / "part.xml", R"(<mujoco><option timestep="0.002"/></mujoco>)");
  Scenario s;
  s.model = (dir / "main.xml").string();
  const std::string first = InputsHash(s);
  EXPECT_EQ(first.size(), 16u);
  EXPECT_EQ(InputsHash(s), first);                   // nothing but the inputs: the same again
  EXPECT_EQ(InputsHash(s, XSTIFF_VERSION), first);   // the default is the built tool's version
  EXPECT_NE(InputsHash(s, "0.0.0-other"), first);

  // the hash is of the bytes the run's model was compiled from: a scenario prepared before
  // the edit keeps its own, one prepared after it sees the edit
  Scenario loaded = s;
  loaded.prepared = PrepareRunModel(s);
  test::WriteText(dir / "part.xml", R"(<mujoco><option timestep="0.001"/></mujoco>)");
  EXPECT_EQ(InputsHash(loaded), first);
  EXPECT_NE(InputsHash(s), first);

  // the resolved scenario is the other hash; the inputs hash does not see it
  Scenario other = s;
  other.duration = 3;
  EXPECT_EQ(InputsHash(other), InputsHash(s));
  EXPECT_NE(ResolvedHash(other), ResolvedHash(s));
}

}  // namespace
}  // namespace xstiff
