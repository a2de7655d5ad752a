// batch/shard_marker.h: a merge names the shard a missing run belongs to.
#include "batch/shard_marker.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace xstiff::test {
namespace {

TEST(ShardMarker, AMissingRunNamesItsShardWhetherItsFolderExistsOrNot) {
  const auto dir = TempDir("shard_marker");
  const std::string one = (dir / "shard_1").string(), three = (dir / "shard_3").string();
  WriteShardMarker(OutputLayout(one), 1, 3);
  WriteShardMarker(OutputLayout(three), 3, 3);
  const std::vector<ShardMarker> markers = ReadShardMarkers({one, three, (dir / "absent").string()});
  ASSERT_EQ(markers.size(), 2u);
  // run i is in shard i mod 3 + 1 (run_list.h Shard)
  EXPECT_NE(MissingRunDetail(markers, 4).find("shard 2/3 is missing"), std::string::npos) << MissingRunDetail(markers, 4);
  EXPECT_NE(MissingRunDetail(markers, 4).find("--shard 2/3 --resume"), std::string::npos);
  EXPECT_NE(MissingRunDetail(markers, 5).find("shard 3/3 (" + three + ") did not complete it"), std::string::npos)
      << MissingRunDetail(markers, 5);
  EXPECT_EQ(MissingRunDetail({}, 0), "no shard has complete outputs");
}

TEST(ShardMarker, MalformedOrForeignMarkersAreSkipped) {
  const auto dir = TempDir("shard_marker_bad");
  for (const char* text : {"{", "{\"shard\": 4, \"of\": 3}", "{\"shard\": \"1\"}", "[]"}) {
    WriteText(dir / "shard.json", text);
    EXPECT_TRUE(ReadShardMarkers({dir.string()}).empty()) << text;
  }
  const auto mixed = TempDir("shard_marker_mixed");
  WriteShardMarker(OutputLayout((mixed / "a").string()), 1, 2);
  WriteShardMarker(OutputLayout((mixed / "b").string()), 2, 3);
  const auto markers = ReadShardMarkers({(mixed / "a").string(), (mixed / "b").string()});
  EXPECT_NE(MissingRunDetail(markers, 0).find("different shard counts"), std::string::npos);
}

}  // namespace
}  // namespace xstiff::test
