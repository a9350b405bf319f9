// RunRecord: JSON round trip (including non-finite numbers) and CSV rows.

#include <gtest/gtest.h>

#include <sstream>

#include "test_problems.hpp"

namespace lo = landergait::optim;

TEST(RunRecord, JsonRoundTripOfARealRun) {
  auto p = lo::testing::make_hs071();
  lo::SolverOptions o;
  o.run.seed = 99;
  const lo::RunRecord r = lo::solve("nlopt:slsqp", *p, o);
  const nlohmann::json j = lo::to_json(r);
  EXPECT_EQ(j.at("status"), "Converged");
  EXPECT_EQ(j.at("seed"), 99u);
  EXPECT_EQ(j.at("options").at("run").at("seed"), 99u);
  EXPECT_TRUE(j.at("options").contains("nlopt"));
  const lo::RunRecord back = nlohmann::json::parse(j.dump()).get<lo::RunRecord>();
  EXPECT_EQ(back.best_x, r.best_x) << "doubles must round-trip exactly";
  EXPECT_EQ(back.best_objective, r.best_objective);
  EXPECT_EQ(back.max_violation, r.max_violation);
  EXPECT_EQ(back.status, r.status);
  EXPECT_EQ(back.objective_evaluations, r.objective_evaluations);
  EXPECT_EQ(back.history.size(), r.history.size());
  EXPECT_EQ(back.options, r.options);
  EXPECT_EQ(lo::to_json(back), j);
}

TEST(RunRecord, NonFiniteNumbersSurviveJson) {
  lo::RunRecord r;
  r.status = lo::Status::Stopped;
  r.best_x = {1.0, -lo::kInfinity};
  const lo::RunRecord back = nlohmann::json::parse(lo::to_json(r).dump()).get<lo::RunRecord>();
  EXPECT_EQ(back.best_objective, lo::kInfinity);
  EXPECT_EQ(back.max_violation, lo::kInfinity);
  EXPECT_EQ(back.best_x[1], -lo::kInfinity);
  EXPECT_EQ(back.status, lo::Status::Stopped);
}

TEST(RunRecord, CsvRowMatchesHeader) {
  lo::RunRecord r;
  r.solver = "nlopt:mlsl(slsqp)";
  r.status = lo::Status::MaxEvaluations;
  r.message = "budget, \"quoted\"";
  r.best_x = {0.1, 2.0};
  r.best_objective = 1.0 / 3.0;
  std::ostringstream out;
  lo::write_csv(out, {r});
  const std::string text = out.str();
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header, lo::csv_header());
  const std::string row = lo::csv_row(r);
  EXPECT_NE(row.find("\"budget, \"\"quoted\"\"\""), std::string::npos) << row;
  EXPECT_NE(row.find("0.33333333333333331"), std::string::npos) << "17 significant digits";
  EXPECT_NE(row.find("0.10000000000000001;2"), std::string::npos) << row;
  EXPECT_NE(row.find(",MaxEvaluations,"), std::string::npos);
  // Same number of fields as the header, counting commas outside quotes.
  const auto fields = [](const std::string& line) {
    int n = 1;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  EXPECT_EQ(fields(row), fields(header));
}

TEST(Status, NamesRoundTrip) {
  for (lo::Status s : {lo::Status::Converged, lo::Status::AcceptableConverged, lo::Status::MaxEvaluations,
                       lo::Status::MaxIterations, lo::Status::MaxTime, lo::Status::Infeasible, lo::Status::Diverged,
                       lo::Status::RoundoffLimited, lo::Status::Stopped, lo::Status::Failed, lo::Status::InvalidInput})
    EXPECT_EQ(lo::status_from_string(lo::to_string(s)), s);
  EXPECT_THROW(lo::status_from_string("Great"), std::invalid_argument);
}
