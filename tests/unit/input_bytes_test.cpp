// Input files are checked as bytes and as files before they are parsed: NUL and control
// characters, invalid UTF-8 and non-ASCII outside strings are errors at their line and column
// (toml++ 3.3 hit its own assertions on some of them), and folders, empty files and missing
// files named by a study or sweep say what is wrong, where the name was given.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "rubdyn/core/error.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_studies.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

InputError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "", "");
}

InputError model_error(const std::string& text) {
  return error_of([&] { read_model_string(text, "m.toml"); });
}

TEST(InputBytes, BadBytesAreErrorsAtTheirLineAndColumn) {
  struct Case {
    std::string text;
    int line, column;
    std::string message;
  };
  const Case cases[] = {
      {std::string("[\0]\n", 4), 1, 2, "a NUL byte"},
      {"name = \"x\"\ng\xcf\xbf = 1\n", 2, 2, "a non-ASCII character outside a string"},
      {"name = \"a\xff\"\n", 1, 10, "invalid UTF-8"},
      {"name = \"\xc0\xaf\"\n", 1, 9, "invalid UTF-8"},          // overlong '/'
      {"name = \"\xed\xa0\x80\"\n", 1, 9, "invalid UTF-8"},      // a surrogate
      {"name = \"\xf4\x90\x80\x80\"\n", 1, 9, "invalid UTF-8"},  // beyond U+10FFFF
      {"name = \"x\xe2\x82\"\n", 1, 10, "invalid UTF-8"},        // truncated
      {"# \xc3\xa9\nname = \"\x01\"\n", 2, 9, "control character U+0001"},
      {"name = 'a'\r\nz = 1\r\n\x7f", 3, 1, "control character U+007F"},
      {"a = \"\"\"x\n\"\"\"\"\nb = 1\xcf\xbf\n", 3, 6, "non-ASCII"},
      // toml++ asserts that a header's name starts with a key character (found by fuzzing).
      {"[\n", 1, 2, "expected a table name after '['"},
      {"x = 1\n  [[ !a]]\n", 2, 6, "expected a table name after '['"},
      // ... that a quote right after a bare value is followed by no letter of U+00A1..U+0499
      // (its __builtin_unreachable), and that a digit follows a date's 'T' (an assertion).
      {"n=3\"\xcf\xb0", 1, 5, "a non-ASCII character in a value"},
      {"a=1['\xcf\xb0", 1, 6, "a non-ASCII character in a value"},
      {"t = 1ial-09-52 4\n", 1, 16, "a date and a time are written"},
      {"s = \"\"\"\\\xcd\xbd\"\"\"", 1, 9, "invalid escape"},
      {"s = \"\"\"\\\n\xef\xbb\xbd\"\"\"", 1, 8, "U+FEFD cannot follow a backslash"},
      // ... also after whitespace toml++ knows beyond ASCII (U+FEFF), which it skips too.
      {"s = \"\"\"\\\n\xef\xbb\xbf\xef\xbb\xaf\"\"\"", 1, 8, "U+FEEF cannot follow a backslash"},
      // ... and through ASCII and non-ASCII whitespace mixed.
      {"s = \"\"\"\\\n\xef\xbb\xbf\n\xef\xbb\x83\"\"\"", 1, 8, "U+FEC3 cannot follow a backslash"},
      {"s = \"\"\"\\\t\xcc\xbf\"\"\"", 1, 8, "U+033F cannot follow a backslash"},
      {"k = 1979-05-27t:", 1, 15, "expected the time"},
      {"d = [1, {a = [}]}", 1, 15, "unexpected '}': the innermost bracket open is '['"},
  };
  for (const Case& c : cases) {
    const InputError e = model_error(c.text);
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_EQ(e.where().column, c.column) << e.what();
    EXPECT_NE(e.detail().find(c.message), std::string::npos) << e.what();
  }
}

TEST(InputBytes, TextInStringsCommentsAndQuotedKeysMayBeAnyUnicode) {
  // Past the byte check, the first error is the model's own (no [units]).
  const InputError e = model_error(
      "name = \"Ротор \\\"ü\\\" 🚀\" # комментарий\n\"ключ\" = 'é'\n"
      "v = [\n  [\n 1\n ],\n { a = 1 }\n]\n"
      "t = \"\"\"a\n\"ä\" \\\n b\"\"\"\nl = '''\n'ö'''\n");
  EXPECT_EQ(e.key(), "units") << e.what();
}

class InputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubdyn-input-files-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
           std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(InputFiles, AFolderOrAnEmptyFileSaysSo) {
  // Both used to say "'units': missing".
  EXPECT_NE(error_of([&] { read_model_file(dir.string()); }).detail().find("a folder, not a file"),
            std::string::npos);
  std::ofstream(dir / "empty.toml").close();
  EXPECT_EQ(error_of([&] { read_model_file((dir / "empty.toml").string()); }).detail(),
            "the file is empty");
  std::ofstream(dir / "comments.toml") << "# nothing\n\n";
  EXPECT_EQ(error_of([&] { read_model_file((dir / "comments.toml").string()); }).detail(),
            "the file holds no keys, only comments");
  EXPECT_NE(error_of([&] { read_model_file((dir / "none.toml").string()); })
                .detail()
                .find("cannot open the file: No such file or directory"),
            std::string::npos);
}

TEST_F(InputFiles, AnEndlessFileIsCutShort) {
  // A model.file of /dev/zero used to be read until the memory ran out.
  EXPECT_NE(error_of([] { read_model_file("/dev/zero"); }).detail().find("larger than 64 MiB"),
            std::string::npos);
}

TEST_F(InputFiles, AMissingModelIsAnErrorAtTheStudysLine) {
  std::ofstream(dir / "study.toml") << "title = \"t\"\n[model]\nfile = \"rotor.toml\"\n";
  const InputError e = error_of([&] { read_study_file((dir / "study.toml").string()); });
  EXPECT_EQ(e.where().file, (dir / "study.toml").string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "model.file");
  EXPECT_NE(e.detail().find("cannot read the model " + (dir / "rotor.toml").string()),
            std::string::npos)
      << e.what();
}

TEST_F(InputFiles, AMissingStudyIsAnErrorAtTheSweepsLine) {
  std::ofstream(dir / "sweep.toml")
      << "title = \"s\"\nstudy = \"base.toml\"\n[[parameter]]\npath = \"speed.rpm\"\n"
      << "values = [1000]\n";
  const SweepDefinition sweep = read_sweep_file((dir / "sweep.toml").string());
  const InputError e = error_of([&] { read_sweep_inputs(sweep); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.key(), "study");
  EXPECT_NE(e.detail().find("cannot read the study"), std::string::npos) << e.what();
}

TEST(InputMessages, AnIntegerBeyondDoublePrecisionIsAnError) {
  // It escaped as std::bad_optional_access (exit 3; found by fuzzing).
  const InputError e = model_error(
      "name = \"x\"\n[units]\nsystem = \"SI\"\n[[material]]\n"
      "name = \"s\"\nE = 9007199254740993\n");
  EXPECT_EQ(e.key(), "material[1].E");
  EXPECT_NE(e.detail().find("an integer beyond double precision"), std::string::npos) << e.what();
}

TEST(InputMessages, TypeNamesTakeTheirArticle) {
  EXPECT_NE(model_error("name = 5\n").detail().find("expected a string, got an integer"),
            std::string::npos);
  EXPECT_NE(model_error("name = [1]\n").detail().find("got an array"), std::string::npos);
}

}  // namespace
}  // namespace rubdyn
