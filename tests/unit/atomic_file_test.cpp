// Temporary files of the output writers: exclusive, never through a planted link, removed when a
// write fails, and only our own stale ones cleaned; the output folder's lock.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/detail/atomic_file.hpp"
#include "io/detail/folder_lock.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubdyn-atomic-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
           std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
  }
  fs::path dir;
};

TEST_F(AtomicFile, NeverWritesThroughAPlantedLink) {
  // The old temporary name was predictable (.NAME.PID.tmp) and opened with truncation: a link
  // planted there made rubdyn overwrite the file it pointed to.
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, dir / (".out.csv." + std::to_string(::getpid()) + ".tmp"));
  rubdyn::write_file_atomically(dir / "out.csv", "new content");
  EXPECT_EQ(read_file(victim), "precious");
  EXPECT_EQ(read_file(dir / "out.csv"), "new content");
  EXPECT_FALSE(fs::is_symlink(dir / "out.csv"));
}

TEST_F(AtomicFile, TemporariesAreExclusiveAndRemovedUnlessCommitted) {
  {
    const rubdyn::TemporaryFile a(dir / "x.csv"), b(dir / "x.csv");
    EXPECT_NE(a.path(), b.path());
    EXPECT_TRUE(rubdyn::is_temporary_name(a.path().filename().string())) << a.path();
    EXPECT_EQ(entries(), 2u);
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, AFailedWriteNamesTheFileAndLeavesNoTemporary) {
  // In a child with a 100-byte file size limit (a full disk): the write fails with the target's
  // name and the temporary is gone. The old writer left its temporary behind.
  const fs::path target = dir / "table.csv";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{100, 100};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      rubdyn::write_file_atomically(target, std::string(10000, 'x'));
    } catch (const std::exception& e) {
      ::_exit(std::string(e.what()).find("cannot write " + target.string()) == 0 ? 0 : 2);
    }
    ::_exit(1);
  }
  int status = -1;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, OnlyOurOwnStaleTemporariesAreRemoved) {
  fs::create_directories(dir / "cases" / "case-0002");
  fs::create_directories(dir / "other");
  const fs::path ours[] = {dir / ".summary.json.Ab3dEf9h.rubdyn-tmp",
                           dir / "cases" / "case-0002" / ".transient.h5.00000000.rubdyn-tmp"};
  const fs::path theirs[] = {dir / ".summary.json.Ab3.rubdyn-tmp",
                             dir / "..Ab3dEf9h.rubdyn-tmp",
                             dir / "x.summary.json.Ab3dEf9h.rubdyn-tmp",
                             dir / ".summary.json.Ab3dEf9h.tmp",
                             dir / ".summary.json.1234.tmp",
                             dir / "other" / ".a.csv.Ab3dEf9h.rubdyn-tmp"};
  for (const fs::path& p : ours) std::ofstream(p) << "x";
  for (const fs::path& p : theirs) std::ofstream(p) << "x";
  std::ofstream(dir / "other" / rubdyn::kLockFileName) << "1\n";  // another command's folder
  EXPECT_EQ(rubdyn::remove_stale_temporaries(dir), 2u);
  for (const fs::path& p : ours) EXPECT_FALSE(fs::exists(p)) << p;
  for (const fs::path& p : theirs) EXPECT_TRUE(fs::exists(p)) << p;
}

TEST_F(AtomicFile, AFolderIsLockedOnceAndTheLockFileGoesWithTheLock) {
  {
    const rubdyn::FolderLock lock(dir);
    EXPECT_TRUE(fs::exists(dir / rubdyn::kLockFileName));
    EXPECT_EQ(read_file(dir / rubdyn::kLockFileName), std::to_string(::getpid()) + "\n");
    try {
      const rubdyn::FolderLock second(dir);
      ADD_FAILURE() << "locked twice";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another rubdyn command (process " +
                                           std::to_string(::getpid()) + ")"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir / rubdyn::kLockFileName));
  const rubdyn::FolderLock again(dir);
}

}  // namespace
