// ctest-labels: unit
// the stability criteria in JSON (hydrostatics.json's imo_criteria and each lift's
// criteria): every criterion as {name, value, required, pass}, in order, by one helper
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/output/lifting_report.h"
#include "src/output/results_writer.h"

namespace shipmotion {
namespace {

// each element of json is the criterion of the same index, field by field
void expectCriteria(const Json& json, const std::vector<StabilityCriterion>& criteria) {
  ASSERT_TRUE(json.is_array()) << json;
  ASSERT_EQ(json.size(), criteria.size()) << json;
  for (size_t i = 0; i < criteria.size(); ++i) {
    const Json& item = json[i];
    EXPECT_EQ(item.size(), 4u) << item;
    EXPECT_EQ(item.at("name").get<std::string>(), criteria[i].name) << i;
    EXPECT_EQ(item.at("value").get<double>(), criteria[i].value) << i;
    EXPECT_EQ(item.at("required").get<double>(), criteria[i].required) << i;
    EXPECT_EQ(item.at("pass").get<bool>(), criteria[i].pass) << i;
  }
}

TEST(StabilityCriteriaJson, EveryCriterionInItsOrderWithItsFourFields) {
  const std::vector<StabilityCriterion> criteria = {
      {"heel", 7.5, 10.0, true}, {"residual freeboard", 0.25, 0.5, false}, {"gm", 1.5, 0.15, true}};
  expectCriteria(stabilityCriteriaToJson(criteria), criteria);
  EXPECT_EQ(stabilityCriteriaToJson({}), Json::array());
}

TEST(StabilityCriteriaJson, ImoCriteriaOfALoadingConditionAreThoseEvaluated) {
  // a wall-sided-like curve GZ = GM sin(phi), GM = 0.1 m: the areas pass, GM fails (< 0.15 m)
  const double GM = 0.1;
  std::vector<GzPoint> curve;
  for (int deg = 0; deg <= 80; ++deg) {
    GzPoint point;
    point.heel = degToRad(deg);
    point.GZ = GM * std::sin(point.heel);
    curve.push_back(point);
  }
  HydrostaticTable table;
  table.GM_T_fluid = GM;
  const std::vector<StabilityCriterion> expected = evaluateImoIntactStability(curve, GM);
  ASSERT_EQ(expected.size(), 6u);
  const Json json = hydrostaticTableToJson(table, MassProperties{}, curve);
  expectCriteria(json.at("imo_criteria"), expected);
  EXPECT_FALSE(json.at("imo_criteria").back().at("pass").get<bool>()) << json;
}

TEST(StabilityCriteriaJson, EachLiftCarriesItsCriteria) {
  LiftingCriteria lift;
  lift.name = "module";
  lift.time = 12.0;
  lift.criteria = {{"heel", 3.0, 10.0, true}, {"residual area", 0.01, 0.0, true}};
  LiftingCriteria other = lift;
  other.name = "pipe";
  other.criteria = {{"heel", 12.0, 10.0, false}};
  const Json json = makeLiftingJson({lift, other});
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[0].at("item").get<std::string>(), "module");
  expectCriteria(json[0].at("criteria"), lift.criteria);
  expectCriteria(json[1].at("criteria"), other.criteria);
  EXPECT_FALSE(json[1].at("pass").get<bool>());
}

}  // namespace
}  // namespace shipmotion
