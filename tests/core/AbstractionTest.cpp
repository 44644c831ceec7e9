// Codebook files, the abstraction operator against brute-force means, and bit counts.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "TestWorlds.hpp"
#include "mapcomm/core/Abstraction.hpp"
#include "mapcomm/core/Codebook.hpp"

namespace mapcomm {
namespace {

const std::string kSource = MAPCOMM_SOURCE_DIR;

TEST(CodebookTest, ShippedSetsHaveTheDocumentedCompressedCellCounts) {
  // The table in ../shared/notes/templates.md (15 x 15) and its 7 x 7 counterpart.
  const Codebook big = Codebook::load(kSource + "/scenarios/templates/sensor15x15-16.txt");
  const std::vector<int> expectedBig = {225, 25, 33, 15, 15, 9, 1, 3, 3, 3, 3, 4, 4, 4, 4, 1};
  ASSERT_EQ(big.size(), 16);
  for (int t = 0; t < big.size(); ++t) EXPECT_EQ(big.at(t).compressedCellCount(), expectedBig[static_cast<std::size_t>(t)]) << t;
  EXPECT_EQ(big.fullResolutionIndex(), 0);
  // n = k * n_m + n_a with n_m = 12, n_a = 4: full resolution 2704 bits, the window mean 16.
  EXPECT_EQ(messageBits(big.at(0).compressedCellCount(), 12, 4), 2704);
  EXPECT_EQ(messageBits(big.at(6).compressedCellCount(), 12, 4), 16);
  const Codebook small = Codebook::load(kSource + "/scenarios/templates/sensor7x7-10.txt");
  const std::vector<int> expectedSmall = {49, 17, 7, 7, 9, 1, 3, 3, 3, 3};
  ASSERT_EQ(small.size(), 10);
  for (int t = 0; t < small.size(); ++t) EXPECT_EQ(small.at(t).compressedCellCount(), expectedSmall[static_cast<std::size_t>(t)]) << t;
}

TEST(CodebookTest, EveryGroupOfAShippedTemplateIsDisjoint) {
  const Codebook big = Codebook::load(kSource + "/scenarios/templates/sensor15x15-16.txt");
  for (const CompressionTemplate& t : big.templates()) {
    std::vector<int> seen(225, 0);
    for (const auto& g : t.groups)
      for (int offset : g) EXPECT_EQ(seen[static_cast<std::size_t>(offset)]++, 0) << t.name;
  }
}

TEST(CodebookTest, RejectsBrokenFilesWithTheLine) {
  auto message = [](const std::string& text) {
    try {
      Codebook::parse(text, "bad.txt");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("template x\naaa\n").find("before the 'window'"), std::string::npos);
  EXPECT_NE(message("window 4 4\n").find("odd"), std::string::npos);
  EXPECT_NE(message("window 3 3\ntemplate x\naaa\naa\naaa\n").find("bad.txt:4"), std::string::npos);
  EXPECT_NE(message("window 3 3\ntemplate x\naaa\naaa\n").find("has 2 rows"), std::string::npos);
  EXPECT_NE(message("window 3 3\ntemplate empty\n...\n...\n...\n").find("no labelled cell"), std::string::npos);
  EXPECT_NE(message("window 3 3\n").find("no template"), std::string::npos);
  const Codebook ok = Codebook::parse("window 3 3\n# comment\ntemplate a\n###\n#a#\n###\n", "ok.txt");
  EXPECT_EQ(ok.at(0).compressedCellCount(), 9);
  EXPECT_THROW(ok.checkIndexBits(-1, "x"), std::invalid_argument);
  std::string many = "window 1 1\n";
  for (int i = 0; i < 5; ++i) many += "template t" + std::to_string(i) + "\n#\n";
  EXPECT_THROW(Codebook::parse(many, "many").checkIndexBits(2, "many"), std::invalid_argument);
  EXPECT_NO_THROW(Codebook::parse(many, "many").checkIndexBits(3, "many"));
}

TEST(AbstractionTest, RowsAreBruteForceMeansIncludingEdgeClipping) {
  const Codebook book = Codebook::load(kSource + "/scenarios/templates/sensor15x15-16.txt");
  const GridMap map = testing::ridgeWorld(30, 23, 7);
  const GridShape& grid = map.shape();
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> row(0, grid.rows - 1), col(0, grid.cols - 1);
  for (int trial = 0; trial < 40; ++trial) {
    const Cell centre = trial < 4 ? Cell{trial % 2 ? grid.rows - 1 : 0, trial / 2 ? grid.cols - 1 : 0} : Cell{row(rng), col(rng)};
    for (int theta = 0; theta < book.size(); ++theta) {
      SCOPED_TRACE("centre " + toString(centre) + " theta " + std::to_string(theta));
      // Brute force: label each in-map window cell with its group, average by label.
      std::map<int, std::pair<double, int>> sums;
      const auto& groups = book.at(theta).groups;
      for (std::size_t g = 0; g < groups.size(); ++g)
        for (int offset : groups[g]) {
          const Cell c{centre.row - 7 + offset / 15, centre.col - 7 + offset % 15};
          if (!grid.contains(c)) continue;
          sums[static_cast<int>(g)].first += map.at(c);
          sums[static_cast<int>(g)].second += 1;
        }
      const std::vector<AbstractionRow> rows = abstractionRows(grid, book, theta, centre);
      const std::vector<double> values = applyRows(rows, map.values());
      ASSERT_EQ(rows.size(), sums.size());
      std::size_t i = 0;
      for (const auto& [group, sum] : sums) {
        EXPECT_EQ(static_cast<int>(rows[i].cells.size()), sum.second);
        EXPECT_NEAR(values[i], sum.first / sum.second, 1e-12);
        ++i;
      }
    }
  }
}

TEST(AbstractionTest, AGroupEntirelyOffTheMapIsNotSent) {
  const Codebook book = Codebook::load(kSource + "/scenarios/templates/sensor15x15-16.txt");
  const GridShape grid{20, 20};
  // Top band (theta index 7) at row 0: the band's 5 rows lie above the map.
  EXPECT_TRUE(abstractionRows(grid, book, 7, Cell{0, 10}).empty());
  // Row means at row 0: only the 8 in-map rows remain.
  EXPECT_EQ(abstractionRows(grid, book, 3, Cell{0, 10}).size(), 8u);
}

}  // namespace
}  // namespace mapcomm
