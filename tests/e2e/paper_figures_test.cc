// The paper-layout figures written to disk: all three formats, byte-deterministic across
// threads (figures/paper_figures.h). Ticks and layout: tests/unit/figures/paper_figures_test.cc.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "figures/paper_figures.h"
#include "plot/paper_plot.h"
#include "synthetic_paper_runs.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(PaperFigures, AllThreeFormatsAreWrittenAndByteDeterministicAcrossThreads) {
  const std::vector<test::Shipped> shipped = test::ShippedFigures();
  const test::Shipped& push = shipped[2];
  ASSERT_EQ(push.spec->stem, "fig03_04");
  const PaperFigure fig = BuildPaperFigure(*push.spec, push.file, test::SyntheticRuns(push, 0, 1));
  const fs::path dir = test::TempDir("paper_figures");
  const std::pair<const char*, FigureFormat> formats[] = {
      {"svg", FigureFormat::kSvg}, {"pdf", FigureFormat::kPdf}, {"png", FigureFormat::kPng}};
  for (const auto& [ext, format] : formats) WritePaperFigure((dir / (std::string("a.") + ext)).string(), fig, format);
  // again, two threads at once (PLplot is guarded by one mutex)
  std::thread first([&] {
    for (const auto& [ext, format] : formats) WritePaperFigure((dir / (std::string("b.") + ext)).string(), fig, format);
  });
  std::thread second([&] {
    for (const auto& [ext, format] : formats) WritePaperFigure((dir / (std::string("c.") + ext)).string(), fig, format);
  });
  first.join();
  second.join();
  for (const auto& [ext, format] : formats) {
    const std::string a = ReadBytes(dir / (std::string("a.") + ext));
    ASSERT_GT(a.size(), 1000u) << ext;
    EXPECT_TRUE(a == ReadBytes(dir / (std::string("b.") + ext))) << ext;  // not EXPECT_EQ: no 100 kB diff
    EXPECT_TRUE(a == ReadBytes(dir / (std::string("c.") + ext))) << ext;
  }
  EXPECT_EQ(ReadBytes(dir / "a.svg").rfind("<?xml", 0), 0u);
  EXPECT_EQ(ReadBytes(dir / "a.png").substr(1, 3), "PNG");
  const std::string pdf = ReadBytes(dir / "a.pdf");
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_NE(pdf.find("/CreationDate (D:20000101000000"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace xstiff
