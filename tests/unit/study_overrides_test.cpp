// Sweep overrides: a number set at a key path of a parsed study reaches the Study the reader
// builds, and bad paths fail with a message naming them.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "io/detail/study_document.hpp"
#include "io/detail/study_overrides.hpp"
#include "io/detail/toml_reader.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/interaction/bladed_disk.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

// An inline one-disk model with two interactions: a radial gap and a bladed disk.
const std::string kStudy =
    "title = \"override test\"\n" + test::disk_on_springs_model_table() + R"([speed]
profile = "constant"
rpm = 3000
[[interaction]]
type = "radial_gap"
node = 1
clearance = 0.001
stiffness = 1e7
[[interaction]]
type = "bladed_disk"
node = 1
blades = 16
tip_radius = 0.5
clearance = 0.002
stiffness = 1e6
friction = 0.1
[transient]
duration = 0.01
time_step = 1e-4
)";

TomlDocument document() { return TomlDocument::from_string(kStudy, "study.toml"); }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(StudyOverrides, ParsesDottedKeysAndOneBasedIndices) {
  const auto steps = parse_key_path("interaction[2].friction_values[3]");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].key, "interaction");
  EXPECT_EQ(steps[0].index, 2);
  EXPECT_EQ(steps[1].key, "friction_values");
  EXPECT_EQ(steps[1].index, 3);
  EXPECT_EQ(parse_key_path("damping.g").size(), 2u);
  for (const char* bad : {"", "a..b", "a.", ".a", "a[0].b", "a[x]", "a[1", "a b"})
    EXPECT_THROW(parse_key_path(bad), InputError) << bad;
}

TEST(StudyOverrides, SetValuesReachTheStudy) {
  TomlDocument doc = document();
  EXPECT_EQ(set_number_at_path(doc.mutable_root(), "speed.rpm", 6000), "speed.rpm");
  EXPECT_EQ(set_number_at_path(doc.mutable_root(), "interaction[1].stiffness", 2.5e7),
            "interaction[1].stiffness");
  EXPECT_EQ(set_number_at_path(doc.mutable_root(), "interaction[2].blades", 8.0),
            "interaction[2].blades");
  EXPECT_EQ(set_number_at_path(doc.mutable_root(), "model.disk.mass", 12.5), "model.disk[1].mass");
  const Study s = read_study_document(doc);
  EXPECT_DOUBLE_EQ(s.speed.speed(0.0), 6000 * 2 * 3.14159265358979323846 / 60);  // exact input
  const auto* gap = std::get_if<RadialGapParameters>(&s.interactions[0].parameters);
  ASSERT_NE(gap, nullptr);
  EXPECT_EQ(gap->stiffness, 2.5e7);
  const auto* disk = std::get_if<BladedDiskParameters>(&s.interactions[1].parameters);
  ASSERT_NE(disk, nullptr);
  EXPECT_EQ(disk->blades, 8);  // 8.0 was stored as the TOML integer 8
  EXPECT_EQ(build_interaction(s.interactions[1], *s.model)->contact_points(), 8);
}

TEST(StudyOverrides, AShortPathNeedsTheIndexWhenTheArrayHasSeveralEntries) {
  TomlDocument doc = document();
  const std::string m =
      message_of([&] { set_number_at_path(doc.mutable_root(), "interaction.stiffness", 1.0); });
  EXPECT_NE(m.find("array of 2 entries: give the entry's index, e.g. 'interaction[1]'"),
            std::string::npos)
      << m;
  EXPECT_NE(message_of([&] {
              set_number_at_path(doc.mutable_root(), "interaction[3].k", 1.0);
            }).find("'interaction' has 2 entries, not 3"),
            std::string::npos);
}

TEST(StudyOverrides, ParentTablesMustExistButTheLeafMayBeNew) {
  TomlDocument doc = document();
  EXPECT_NE(message_of([&] {
              set_number_at_path(doc.mutable_root(), "gravity.vector", 1.0);
            }).find("the study has no 'gravity'"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              set_number_at_path(doc.mutable_root(), "title.x", 1.0);
            }).find("'title' is a string, not a table"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              set_number_at_path(doc.mutable_root(), "speed.profile", 1.0);
            }).find("'speed.profile' is a string in the study, not a number"),
            std::string::npos);
  // A new leaf is set; the strict reader then rejects a key the table does not have.
  set_number_at_path(doc.mutable_root(), "speed.rmp", 1.0);
  const std::string m = message_of([&] { read_study_document(doc); });
  EXPECT_NE(m.find("'speed.rmp': unknown key"), std::string::npos) << m;
}

TEST(StudyOverrides, AFractionAtAnIntegerKeyIsAClearErrorAtItsLine) {
  TomlDocument doc = document();
  set_number_at_path(doc.mutable_root(), "interaction[2].blades", 16.5);
  const std::string m = message_of([&] { read_study_document(doc); });
  EXPECT_NE(m.find("'interaction[2].blades': expected an integer"), std::string::npos) << m;
}

TEST(StudyOverrides, AValueSetInPlaceKeepsItsLineInTheReadersMessages) {
  TomlDocument doc = document();
  set_number_at_path(doc.mutable_root(), "interaction[1].stiffness", -1.0);  // was 1e7: a float
  const std::string m = message_of([&] { read_study_document(doc); });
  // "stiffness = 1e7" is line 30 of kStudy.
  EXPECT_NE(m.find("study.toml:30:13: 'interaction[1].stiffness': expected a positive number"),
            std::string::npos)
      << m;
}

TEST(StudyOverrides, NonFiniteValuesAreRefused) {
  TomlDocument doc = document();
  EXPECT_THROW(set_number_at_path(doc.mutable_root(), "speed.rpm", std::nan("")), InputError);
}

}  // namespace
}  // namespace rubdyn
