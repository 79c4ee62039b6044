// Pictures: several drawn by one batch of gnuplot processes (started with them, or opened
// before them) land under their own names, a failing script leaves no picture and no temporary
// and says why, and the rows kept to draw a long history keep its every peak and trough.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "io/detail/gnuplot.hpp"
#include "io/detail/plot_series.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

std::string head(const fs::path& file, std::size_t n) {
  std::ifstream in(file, std::ios::binary);
  std::string text(n, '\0');
  in.read(text.data(), static_cast<std::streamsize>(n));
  return text;
}

class Pictures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("rubdyn-pictures-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::size_t files() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
  }
  fs::path dir;
};

TEST_F(Pictures, ABatchDrawsEachPictureUnderItsOwnName) {
  PictureBatch batch;
  batch.add("set title 'one'\nplot sin(x)\n", dir / "one", 400, 300);
  // The second picture must not inherit the first one's settings (its title, a datablock).
  batch.add("$D << EOD\n0 0\n1 1\nEOD\nplot $D with lines\n", dir / "two", 300, 300,
            {.svg = false});
  batch.add("set size ratio -1\nplot cos(x)\n", dir / "three", 500, 200);
  batch.start();
  batch.finish();
  for (const char* name : {"one", "two", "three"})
    EXPECT_EQ(head(dir / (std::string(name) + ".png"), 4), "\x89PNG") << name;
  EXPECT_NE(head(dir / "one.svg", 200).find("<svg"), std::string::npos);
  EXPECT_NE(head(dir / "three.svg", 200).find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "two.svg"));
  EXPECT_EQ(files(), 5u);  // no script, log or temporary left
}

TEST_F(Pictures, AFailingScriptLeavesNoPictureAndSaysWhy) {
  PictureBatch batch;
  batch.add("plot sin(x)\n", dir / "good");
  batch.add("plot $Missing with lines\n", dir / "bad");
  try {
    batch.finish();
    FAIL() << "expected gnuplot to fail";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gnuplot failed on"), std::string::npos) << what;
    EXPECT_NE(what.find((dir / "bad.png").string()), std::string::npos) << what;
    EXPECT_NE(what.find("Missing"), std::string::npos) << what;  // gnuplot's own message
  }
  // The process that drew "bad" drew "good" too; none of its files is kept half-done.
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  EXPECT_FALSE(fs::exists(dir / "good.png"));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().extension(), ".svg") << entry.path();  // none is a temporary
}

TEST_F(Pictures, ABatchOpenedEarlyDrawsTheSameAndCleansUp) {
  // Opened before the pictures are known (gnuplot starts during a run), then handed them.
  PictureBatch batch;
  batch.open(dir);
  batch.add("set title 'one'\nplot sin(x)\n", dir / "one", 400, 300);
  batch.add("plot cos(x)\n", dir / "two", 300, 300, {.svg = false});
  batch.finish();
  EXPECT_EQ(head(dir / "one.png", 4), "\x89PNG");
  EXPECT_EQ(head(dir / "two.png", 4), "\x89PNG");
  EXPECT_NE(head(dir / "one.svg", 200).find("<svg"), std::string::npos);
  EXPECT_EQ(files(), 3u);  // no script, log or temporary left

  PictureBatch failing;
  failing.open(dir);
  failing.add("plot $Missing with lines\n", dir / "bad");
  try {
    failing.finish();
    FAIL() << "expected gnuplot to fail";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "bad.png").string()), std::string::npos) << what;
    EXPECT_NE(what.find("Missing"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  EXPECT_FALSE(fs::exists(dir / "bad.svg"));  // the SVG process fails on it too
  EXPECT_EQ(files(), 3u);                     // the three above, no temporary

  // Opened and never used (a run that draws nothing): gnuplot ends, nothing is left.
  {
    PictureBatch unused;
    unused.open(dir);
  }
  EXPECT_EQ(files(), 3u);
}

TEST(PlotRows, ShortHistoriesAreDrawnWhole) {
  EXPECT_EQ(envelope_rows(5, 2, {[](std::size_t k) { return double(k); }}).size(), 5u);
  EXPECT_EQ(strided_rows(5, 10), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(strided_rows(0, 10).empty());
}

TEST(PlotRows, TheEnvelopeKeepsEveryPeakAndTroughInOrder) {
  // 100 periods of a beating sine over 100 000 rows, kept in 500 runs: the curve drawn through
  // the kept rows reaches the same extremes as the whole one in every run.
  const std::size_t count = 100'000, buckets = 500;
  const auto value = [](std::size_t k) {
    const double t = static_cast<double>(k) / count;
    return std::sin(2 * M_PI * 100 * t) * (1 + 0.5 * std::cos(2 * M_PI * 3 * t));
  };
  const std::vector<std::size_t> rows = envelope_rows(count, buckets, {value});
  EXPECT_LE(rows.size(), 3 * buckets + 1);
  EXPECT_EQ(rows.front(), 0u);
  EXPECT_EQ(rows.back(), count - 1);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  EXPECT_EQ(std::adjacent_find(rows.begin(), rows.end()), rows.end());  // no row twice
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * count / buckets, end = (b + 1) * count / buckets;
    double low = value(first), high = value(first), kept_low = 1e300, kept_high = -1e300;
    for (std::size_t k = first; k < end; ++k) {
      low = std::min(low, value(k));
      high = std::max(high, value(k));
    }
    for (std::size_t k : rows)
      if (k >= first && k < end) {
        kept_low = std::min(kept_low, value(k));
        kept_high = std::max(kept_high, value(k));
      }
    EXPECT_EQ(kept_low, low) << "run " << b;
    EXPECT_EQ(kept_high, high) << "run " << b;
  }
  // Two curves: the extremes of each are kept.
  const auto other = [&](std::size_t k) { return -value(k) * value(k); };
  EXPECT_LE(envelope_rows(count, buckets, {value, other}).size(), 5 * buckets + 1);
}

}  // namespace
}  // namespace rubdyn
