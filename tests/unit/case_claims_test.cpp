// Cases shared among processes by claims: each case is claimed by exactly one of several
// processes claiming at once, a new sweep forgets an earlier one's claims, and a claim that
// cannot be written says where.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "io/detail/case_claims.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

class Claims : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("rubdyn-claims-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(Claims, EachCaseGoesToExactlyOneOfProcessesClaimingAtOnce) {
  const fs::path folder = start_claims(dir);
  constexpr int kCases = 200, kProcesses = 3;
  // Each process claims every case in its own order and writes down the ones it won.
  for (int p = 0; p < kProcesses; ++p) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const CaseClaims claims(folder);
      std::ofstream won(dir / ("won-" + std::to_string(p)));
      for (int i = 0; i < kCases; ++i) {
        const int id = (i + p * kCases / kProcesses) % kCases;
        if (claims.claim(static_cast<std::size_t>(id))) won << id << "\n";
      }
      won.close();
      ::_exit(0);
    }
  }
  for (int p = 0; p < kProcesses; ++p) {
    int status = 0;
    ::wait(&status);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  std::multiset<int> won;
  for (int p = 0; p < kProcesses; ++p) {
    std::ifstream in(dir / ("won-" + std::to_string(p)));
    for (int id; in >> id;) won.insert(id);
  }
  EXPECT_EQ(won.size(), static_cast<std::size_t>(kCases));  // none twice
  for (int id = 0; id < kCases; ++id) EXPECT_EQ(won.count(id), 1u) << id;
  // Claimed once, never again.
  EXPECT_FALSE(CaseClaims(folder).claim(7));
}

TEST_F(Claims, ANewSweepForgetsTheClaimsOfAKilledOne) {
  const fs::path folder = start_claims(dir);
  EXPECT_TRUE(CaseClaims(folder).claim(3));
  EXPECT_FALSE(CaseClaims(folder).claim(3));
  start_claims(dir);  // the next sweep on the folder
  EXPECT_TRUE(CaseClaims(folder).claim(3));
  remove_claims(dir);
  EXPECT_FALSE(fs::exists(folder));
}

TEST_F(Claims, AClaimThatCannotBeWrittenNamesTheFile) {
  // The claims folder is gone (removed under a running sweep): an error, not a lost case.
  const fs::path folder = start_claims(dir);
  remove_claims(dir);
  try {
    CaseClaims(folder).claim(12);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((folder / "case-000012").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rubdyn
