// The catalogues of choices (catalogue.hpp): every entry's name parses back to it, names are
// unique, an unknown name is refused naming the known ones, and the descriptions the tools
// print say what the code does.
#include "qmcrad/solver/catalogue.hpp"

#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/quality.hpp"
#include "qmcrad/solver/render.hpp"

namespace sv = qmcrad::solver;

namespace {

// Each entry of a catalogue of kinds: its name parses to its kind, and its kind names it.
template <class Info, class Parse, class Name>
void round_trips(std::span<const Info> catalogue, Parse parse, Name name) {
  std::set<std::string> seen;
  for (const Info& i : catalogue) {
    EXPECT_TRUE(seen.insert(std::string(i.name)).second) << i.name;
    EXPECT_FALSE(i.description.empty()) << i.name;
    EXPECT_EQ(parse(i.name), i.kind) << i.name;
    EXPECT_EQ(name(i.kind), i.name);
  }
  EXPECT_EQ(sv::catalogue_names(catalogue).size(), catalogue.size());
}

TEST(Catalogue, EveryChoiceRoundTrips) {
  round_trips(sv::termination_catalogue(), sv::parse_termination, sv::termination_name);
  round_trips(sv::layout_catalogue(), sv::parse_layout, sv::layout_name);
  round_trips(sv::light_choice_catalogue(), sv::parse_light_choice, sv::light_choice_name);
  round_trips(sv::pixel_samples_catalogue(), sv::parse_pixel_samples, sv::pixel_samples_name);
}

TEST(Catalogue, AnUnknownNameIsRefusedNamingTheKnownOnes) {
  try {
    sv::parse_light_choice("nearest");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown light choice 'nearest' (known: auto, all, local, stratified, permutation)");
  }
  EXPECT_THROW(sv::parse_pixel_samples("sobol"), std::invalid_argument);
  EXPECT_THROW(sv::quality_level("best"), std::invalid_argument);
  EXPECT_EQ(sv::catalogue_help(sv::pixel_samples_catalogue()).find("owen-sobol ("), 0u);
}

TEST(Catalogue, TheDefaultsAreEntries) {
  const sv::RenderOptions o;
  EXPECT_EQ(sv::light_choice_name(o.light_choice), "auto");
  EXPECT_EQ(sv::pixel_samples_name(o.pixel_samples), "owen-sobol");
}

TEST(Catalogue, AutosDescriptionSaysItsThresholds) {
  const std::string d(sv::light_choice_catalogue().front().description);
  EXPECT_EQ(sv::light_choice_catalogue().front().kind, sv::LightChoice::Auto);
  EXPECT_NE(d.find("all up to " + std::to_string(sv::kMaxAllLights) + " lights"), std::string::npos) << d;
  EXPECT_NE(d.find("local up to " + std::to_string(sv::kMaxLocalLights)), std::string::npos) << d;
}

TEST(Catalogue, QualityLevelsRiseAndSayWhatTheySet) {
  // From the fastest to the best: paths and the adaptive cap rise, the target falls; each
  // description names its paths and cap as the values hold them.
  const auto levels = sv::quality_catalogue();
  ASSERT_EQ(sv::quality_names(), (std::vector<std::string>{"low", "medium", "high"}));
  for (std::size_t k = 1; k < levels.size(); ++k) {
    EXPECT_GT(levels[k].paths, levels[k - 1].paths);
    EXPECT_GT(levels[k].max_spp, levels[k - 1].max_spp);
    EXPECT_LT(levels[k].pixel_error, levels[k - 1].pixel_error);
  }
  for (const sv::QualityLevel& q : levels) {
    const std::string d(q.description);
    EXPECT_EQ(&sv::quality_level(q.name), &q);
    EXPECT_GT(q.max_spp, q.spp) << q.name;  // adaptive at every level
    EXPECT_NE(d.find("to " + std::to_string(q.max_spp) + " eye rays"), std::string::npos) << d;
    EXPECT_NE(d.find(std::to_string(q.gather) + " gather rays"), std::string::npos) << d;
  }
}

}  // namespace
