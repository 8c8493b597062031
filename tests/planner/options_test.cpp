// Every planner options struct lists its fields (fields.h): each default must lie in its declared
// range, keys must be unique, and the list must be usable to set a value by key.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

#include "fpas/common/fields.h"
#include "fpas/planner/grid_search.h"
#include "fpas/planner/registry.h"

namespace fpas::planner {
namespace {

template <class Options>
std::size_t CheckDefaultsAndKeys(Options options) {
  std::set<std::string> keys;
  std::size_t count = 0;
  ForEachField(options, [&](const std::string& key, const FieldInfo& info, auto& field) {
    ++count;
    EXPECT_TRUE(keys.insert(key).second) << "duplicate key " << key;
    EXPECT_FALSE(info.doc.empty()) << key;
    EXPECT_LE(info.min, info.max) << key;
    using T = std::remove_cvref_t<decltype(field)>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const double value = static_cast<double>(field);
      EXPECT_GE(value, info.min) << key << " = " << value;
      EXPECT_LE(value, info.max) << key << " = " << value;
      // The default reads back through the text form (what --set and run.json use).
      if (std::isfinite(value)) {
        Options copy = options;
        EXPECT_TRUE(SetFieldFromText(copy, "test", key, FormatFieldValue(field))) << key;
      }
    } else if constexpr (NamedEnum<T>) {
      EXPECT_NE(EnumName(field), "?") << key;
    }
  });
  return count;
}

TEST(PlannerOptions, EveryDefaultLiesInItsRangeAndKeysAreUnique) {
  EXPECT_GT(CheckDefaultsAndKeys(TraversabilityOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(MapOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(FrontierOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(RrtOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(GainOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(DsvpGraphOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(GridSearchOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(ContourOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(SharedPlannerOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(FpasOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(FarOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(GridPlannerOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(OracleOptions{}), 0U);
  EXPECT_GT(CheckDefaultsAndKeys(PlannerConfig{}), 0U);
}

TEST(PlannerOptions, TheConfigListsTheSharedOptionsOnceAndReachesEveryPlanner) {
  PlannerConfig config;
  std::size_t shared_keys = 0;
  ForEachField(config, [&](const std::string& key, const FieldInfo&, auto&) {
    if (key.find("shared.") != std::string::npos) {
      ++shared_keys;
      EXPECT_EQ(key.rfind("shared.", 0), 0U) << key << ": a planner section repeats the shared options";
    }
  });
  EXPECT_EQ(shared_keys, CheckDefaultsAndKeys(SharedPlannerOptions{}));

  EXPECT_TRUE(SetFieldFromText(config, "--set", "shared.map.resolution_m", "0.25"));
  EXPECT_TRUE(SetFieldFromText(config, "--set", "fpas.stage_margin", "literal"));
  EXPECT_TRUE(SetFieldFromText(config, "--set", "far.max_edge_m", "20"));
  EXPECT_TRUE(SetFieldFromText(config, "--set", "grid.caution_radius_m", "0.5"));
  EXPECT_TRUE(SetFieldFromText(config, "--set", "oracle.replan_deviation_m", "3"));
  EXPECT_FALSE(SetFieldFromText(config, "--set", "fpas.shared.seed", "2"));
  EXPECT_THROW(SetFieldFromText(config, "--set", "shared.map.key_threads", "0"), InputError);
  EXPECT_EQ(config.Fpas().shared.map.resolution_m, 0.25);
  EXPECT_EQ(config.Far().shared.map.resolution_m, 0.25);
  EXPECT_EQ(config.Fpas().stage_margin, StageMargin::kLiteral);
  EXPECT_EQ(config.Far().max_edge_m, 20.0);
  EXPECT_EQ(config.Grid().caution_radius_m, 0.5);
  EXPECT_EQ(config.Oracle().replan_deviation_m, 3.0);
}

TEST(PlannerRegistry, OwnsNamesDescriptionsAndGroundTruthNeeds) {
  std::set<std::string> names;
  for (const PlannerInfo& info : Planners()) {
    EXPECT_TRUE(names.insert(std::string(info.name)).second) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_EQ(NeedsGroundTruth(info.name), info.needs_ground_truth) << info.name;
    EXPECT_EQ(FindPlanner(info.name), &info);
  }
  EXPECT_EQ(names.size(), PlannerNames().size());
  EXPECT_EQ(FindPlanner("astar"), nullptr);
  EXPECT_FALSE(NeedsGroundTruth("astar"));
}

}  // namespace
}  // namespace fpas::planner
