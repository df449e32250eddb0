// Studies: expansion of series × zipped refinements, override errors naming the study path,
// run_study with a fake runner of known rates, and the files it writes.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/problem_parser.hpp"
#include "io/study.hpp"

using namespace pum;
using nlohmann::json;

namespace {

const std::string source_dir = PUM_SOURCE_DIR;

const char* two_series_study = R"({
  "description": "MLS h-convergence",
  "base": {"nodes": {"kind": "grid", "n": [5, 5]}, "pu": {"kind": "mls"}},
  "series": [{"label": "MLS n=1", "set": {"pu.order": 1}},
             {"label": "MLS n=2", "set": {"pu.order": 2, "pu.weight.kind": "quartic_spline"}}],
  "refine": {"nodes.n": [[5, 5], [9, 9], [17, 17], [33, 33]],
             "integration.cells": [[4, 4], [8, 8], [16, 16], [32, 32]]}
})";

InputError study_error(const std::string& text, const std::string& base_dir = ".") {
  try {
    parse_study(json::parse(text), base_dir);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << text);
  return InputError("", "");
}

std::vector<std::vector<std::string>> read_csv(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string field; std::getline(s, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fake runner: dofs = nx·ny, errors C·dofs^(−p/2), so the rate in h is exactly p:
/// L2 p = 2, H1 p = 1, energy p = 1 (order 1); one more for order 2.
json fake_run(const json& problem) {
  const ProblemSpec spec = parse_problem(problem);  // the runs are valid, resolved problems
  const double dofs = static_cast<double>(spec.nodes.n[0] * spec.nodes.n[1]);
  const int extra = spec.pu.order - 1;
  return {{"nodes", spec.nodes.n[0] * spec.nodes.n[1]},
          {"dofs", spec.nodes.n[0] * spec.nodes.n[1]},
          {"nonzeros", 9 * spec.nodes.n[0] * spec.nodes.n[1]},
          {"errors",
           {{"l2", 3.0 * std::pow(dofs, -(2.0 + extra) / 2.0)},
            {"h1", 2.0 * std::pow(dofs, -(1.0 + extra) / 2.0)},
            {"energy", 0.5 * std::pow(dofs, -(1.0 + extra) / 2.0)}}},
          {"timings", spec.pu.order == 1 ? json{{"setup", 0.001}, {"pu_eval", 0.002}, {"assembly", 0.003},
                                                {"dependencies", 0.0005}, {"solve", 0.004}, {"condition", 0.0006},
                                                {"post", 0.005}, {"total", 0.015}}
                                          : json{{"setup", 0.001}, {"pu_eval", 0.002}, {"assembly", 0.003},
                                                {"dependencies", 0.0005}, {"solve", 0.004}, {"post", 0.005},
                                                {"total", 0.015}}},
          {"condition", spec.pu.order == 1 ? json(1234.5) : json()}};
}

}  // namespace

TEST_CASE("a study expands into series × zipped refinement steps", "[io][study]") {
  const StudySpec spec = parse_study(json::parse(two_series_study), ".");
  REQUIRE(spec.series.size() == 2);
  CHECK(spec.refine.steps() == 4);
  CHECK(spec.x == StudyAxis::dofs);
  CHECK(spec.norms.size() == 3);
  const std::vector<StudyRun> runs = expand(spec);
  REQUIRE(runs.size() == 8);
  const int n[] = {5, 9, 17, 33};
  for (size_t k = 0; k < runs.size(); ++k) {
    const StudyRun& run = runs[k];
    INFO("run " << k);
    CHECK(run.series == static_cast<Index>(k / 4));
    CHECK(run.step == static_cast<Index>(k % 4));
    CHECK(run.label == (k < 4 ? "MLS n=1" : "MLS n=2"));
    const ProblemSpec p = parse_problem(run.problem);
    CHECK(p.nodes.n == std::array<Index, 2>{n[k % 4], n[k % 4]});
    CHECK(p.integration.cells_x == n[k % 4] - 1);  // zipped with nodes.n
    CHECK(p.pu.order == (k < 4 ? 1 : 2));
    CHECK(p.pu.weight.kind == (k < 4 ? WeightKind::cubic_spline : WeightKind::quartic_spline));
    // Resolved per run: the default dilatation follows the overridden order.
    CHECK(p.pu.dilatation.factor == (k < 4 ? 2.0 : 2.8));
    CHECK(run.problem == to_json(p));  // the run carries the resolved problem
  }

  // A series' own refine replaces the study's; without series there is one, without refine one step.
  const StudySpec own = parse_study(json::parse(R"({
      "base": {}, "refine": {"nodes.n": [[5, 5], [9, 9]]},
      "series": [{"label": "a"}, {"label": "b", "refine": {"nodes.n": [[3, 3], [4, 4], [6, 6]]}}]})"), ".");
  const std::vector<StudyRun> own_runs = expand(own);
  REQUIRE(own_runs.size() == 5);
  CHECK(parse_problem(own_runs[4].problem).nodes.n == std::array<Index, 2>{6, 6});
  const std::vector<StudyRun> single = expand(parse_study(json::parse(R"({"description": "d", "base": {}})"), "."));
  REQUIRE(single.size() == 1);
  CHECK(single[0].label == "d");
  CHECK(single[0].problem == to_json(parse_problem(json::object())));
}

TEST_CASE("study overrides: null removes a key, kinds can change", "[io][study]") {
  const StudySpec spec = parse_study(json::parse(R"({
      "base": {"pu": {"kind": "mls", "order": 2}},
      "series": [{"label": "FE", "set": {"pu.kind": "fe_hats", "pu.order": null}}],
      "refine": {"nodes.n": [[3, 3], [5, 5]]}})"), ".");
  const std::vector<StudyRun> runs = expand(spec);
  REQUIRE(runs.size() == 2);
  const ProblemSpec p = parse_problem(runs[1].problem);
  CHECK(p.pu.kind == PuKind::fe_hats);
  CHECK(p.essential.method == EssentialMethod::direct);
  CHECK(p.integration.cells_x == 4);
}

TEST_CASE("study errors name the study path of the offending value", "[io][study]") {
  {
    const InputError e = study_error(R"({"base": {}, "refine": {"nodes.n": [[5,5],[9,9],[17,17],[33,33]],
                                                                 "integration.cells": [[4,4],[8,8],[16,16]]}})");
    // Keys are read in sorted order: integration.cells comes first and sets the length.
    CHECK(std::string(e.what()) == "refine.nodes.n: expected 3 values like refine.integration.cells, got 4");
  }
  CHECK(study_error(R"({"base": {}, "series": [{"set": {"pu.ordr": 2}}]})").path() == "series.0.set.pu.ordr");
  {
    const InputError e = study_error(R"({"base": {}, "series": [{}, {"label": "x", "set": {"pu.order": "two"}}]})");
    CHECK(e.path() == "series.1.set.pu.order");
    CHECK_THAT(e.what(), Catch::Contains("run \"x\" step 0: pu.order: expected an integer 0..3, got \"two\""));
  }
  {
    const InputError e = study_error(R"({"base": {}, "refine": {"nodes.n": [[5, 5], [1, 1]]}})");
    CHECK(e.path() == "refine.nodes.n");
    CHECK_THAT(e.what(), Catch::Contains("step 1"));
  }
  CHECK(study_error(R"({"base": {}, "series": [{"set": {"boundary.3.kind": "neumann"}}]})").path() ==
        "series.0.set.boundary.3.kind");
  CHECK(study_error(R"({"base": {}, "series": [{"refine": {"pu.order": [1, 7]}}]})").path() == "series.0.refine.pu.order");
  // A combination: mls with the base's direct imposition.
  CHECK(study_error(R"({"base": {"pu": {"kind": "fe_hats"}, "essential": {"method": "direct"}},
                        "series": [{"set": {"pu.kind": "mls"}}]})").path() == "series.0.set");
  CHECK(study_error(R"({"base": {"pu": {"order": 9}}})").path() == "base.pu.order");
  CHECK(study_error(R"({"series": []})").path() == "base");
  CHECK(study_error(R"({"base": {}, "series": []})").path() == "series");
  CHECK(study_error(R"({"base": {}, "x": "time"})").path() == "x");
  CHECK_THAT(study_error(R"({"base": {}, "x": "time"})").what(),
             Catch::Contains(R"(expected "dofs", "h", "sqrt_dofs" or "seconds", got "time")"));
  CHECK(study_error(R"({"base": {}, "norms": ["l2", "l2"]})").path() == "norms.1");
  CHECK(study_error(R"({"base": {}, "plot": true})").path() == "plot");
  CHECK(study_error(R"({"base": {}, "refine": {"nodes.n": []}})").path() == "refine.nodes.n");
  CHECK(study_error(R"({"base": "no-such-base.json"})").path() == "base");
}

TEST_CASE("a study's base can be a file relative to the study", "[io][study]") {
  const StudySpec spec =
      parse_study(json::parse(R"({"base": "base_problem.json", "refine": {"nodes.n": [[3, 3], [4, 4]]}})"),
                  source_dir + "/tests/io/valid");
  CHECK(spec.base["description"] == "study base");
  const std::vector<StudyRun> runs = expand(spec);
  REQUIRE(runs.size() == 2);
  CHECK(parse_problem(runs[0].problem).nodes.n == std::array<Index, 2>{3, 3});
  const InputError e = study_error(R"({"base": "base_problem.json", "series": [{"set": {"nodes.kind": "halton"}}]})",
                                   source_dir + "/tests/io/valid");
  CHECK(e.path() == "series.0.set.nodes.kind");  // halton with the base's nodes.n
}

TEST_CASE("run_study with a fake runner: progress, results.csv and rates", "[io][study]") {
  const StudySpec spec = parse_study(json::parse(two_series_study), ".");
  std::ostringstream progress;
  int calls = 0;
  const StudyResult result = run_study(spec, [&](const json& p) { ++calls; return fake_run(p); }, progress);
  CHECK(calls == 8);
  REQUIRE(result.runs.size() == 8);
  // One progress line per run.
  const std::string log = progress.str();
  CHECK(std::count(log.begin(), log.end(), '\n') == 8);
  CHECK_THAT(log, Catch::Contains("[8/8] MLS n=2, step 3: nodes 1089, dofs 1089, L2 "));

  const std::vector<SeriesRate> rates = fit_rates(result);
  REQUIRE(rates.size() == 6);
  for (const SeriesRate& r : rates) {
    const int order = static_cast<int>(r.series) + 1;
    const double expected = (r.norm == ErrorNorm::l2 ? 1.0 : 0.0) + order;
    INFO(r.label << " " << spec_name(r.norm));
    CHECK(r.valid);
    CHECK(r.valid_last_two);
    CHECK(r.points == 4);
    CHECK(r.rate_all == Approx(expected).epsilon(1e-12));
    CHECK(r.rate_last_two == Approx(expected).epsilon(1e-12));
  }

  const std::string dir = (std::filesystem::temp_directory_path() / "pum-test-study-csv").string();
  std::filesystem::remove_all(dir);
  PlotOptions no_python;
  no_python.python = "/nonexistent/python3";
  no_python.script = source_dir + "/scripts/plot_study.py";
  // The plot fails (no interpreter): a warning, not an error; the CSV and rates are written anyway.
  const std::string warning = write_study_outputs(result, dir, no_python);
  CHECK_THAT(warning, Catch::Contains("the plots failed (convergence.png, front.png"));
  CHECK_THAT(warning, Catch::Contains("results.csv and rates.md are in"));
  const auto rows = read_csv(dir + "/results.csv");
  REQUIRE(rows.size() == 9);
  CHECK(rows[0] == std::vector<std::string>{"series", "label", "step", "status", "nodes", "dofs", "nonzeros", "h",
                                            "l2", "h1", "energy", "condition", "setup", "pu_eval", "assembly",
                                            "solve", "post", "total", "degree", "dependent", "coefficient_ratio",
                                            "dependencies_time", "condition_time", "nitsche_time",
                                            "orthonormalised_dropped"});
  for (size_t k = 1; k < rows.size(); ++k) {
    const auto& row = rows[k];
    REQUIRE(row.size() == 25);
    const int n[] = {5, 9, 17, 33};
    const double dofs = n[(k - 1) % 4] * n[(k - 1) % 4];
    CHECK(row[0] == std::to_string((k - 1) / 4));
    CHECK(row[2] == std::to_string((k - 1) % 4));
    CHECK(row[3] == "ok");
    CHECK(std::stod(row[5]) == dofs);
    CHECK(std::stod(row[6]) == 9 * dofs);
    CHECK(std::stod(row[7]) == Approx(1.0 / n[(k - 1) % 4]).epsilon(1e-11));  // √(area / nodes)
    const int extra = k > 4 ? 1 : 0;
    CHECK(std::stod(row[8]) == Approx(3.0 * std::pow(dofs, -(2.0 + extra) / 2.0)).epsilon(1e-11));
    CHECK(std::stod(row[9]) == Approx(2.0 * std::pow(dofs, -(1.0 + extra) / 2.0)).epsilon(1e-11));
    CHECK(row[11] == (k <= 4 ? "1234.5" : ""));  // null condition -> empty field
    CHECK(std::stod(row[17]) == Approx(0.015).epsilon(1e-12));
    CHECK(std::stod(row[21]) == Approx(0.0005).epsilon(1e-12));  // timings.dependencies
    CHECK(row[22] == (k <= 4 ? "0.0006" : ""));                    // timings.condition, when estimated
  }
  const std::string md = read_text(dir + "/rates.md");
  CHECK_THAT(md, Catch::Contains("# MLS h-convergence"));
  CHECK_THAT(md, Catch::Contains("| MLS n=1 | 2.00 | 2.00 | 1.00 | 1.00 | 1.00 | 1.00 |"));
  CHECK_THAT(md, Catch::Contains("| MLS n=2 | 3.00 | 3.00 | 2.00 | 2.00 | 2.00 | 2.00 |"));
  const json meta = json::parse(read_text(dir + "/study.json"));
  CHECK(meta["rates"].size() == 6);
  CHECK(meta["rates"][0]["all"].get<double>() == Approx(2.0).epsilon(1e-12));
  // Every run takes 0.015 s: the front is the one most accurate run (in L2, the first norm).
  REQUIRE(meta["front"].size() == 1);
  CHECK(meta["front"][0] == json{{"series", 1}, {"label", "MLS n=2"}, {"step", 3}, {"seconds", 0.015},
                                 {"error", 3.0 * std::pow(33.0 * 33.0, -1.5)}});
  CHECK_THAT(md,
             Catch::Contains("Speed–accuracy front (L2): the runs that no other run beats in both time and error"));
  CHECK_THAT(md, Catch::Contains("| MLS n=2 | 3 | 0.015 | 8.348e-05 |"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("rates over all steps and over the last two differ where the data bend", "[io][study]") {
  // Errors dofs^−1 (rate 2) on the first three steps, then a drop of rate 4 to the last.
  const StudySpec spec = parse_study(json::parse(R"({"base": {}, "x": "dofs", "norms": ["l2"],
      "refine": {"nodes.n": [[4, 4], [8, 8], [16, 16], [32, 32]]}})"), ".");
  std::ostringstream progress;
  const StudyResult result = run_study(spec, [](const json& p) {
    json r = fake_run(p);
    const double dofs = r["dofs"].get<double>();
    r["errors"]["l2"] = dofs < 1000 ? 1.0 / dofs : (1.0 / 256.0) * std::pow(dofs / 256.0, -2.0);
    return r;
  }, progress);
  const std::vector<SeriesRate> rates = fit_rates(result);
  REQUIRE(rates.size() == 1);
  // Independent least squares on (log d, log e) with d = 16·4^s: log d = log 16 + s log 4,
  // log e = −log d for s < 3 and −log 256 − 2(log d − log 256) at s = 3, i.e. −log 256 − 2 log 4 − ... :
  // with t = s log 4, the fitted slope is Σ(t − t̄)(y − ȳ) / Σ(t − t̄)².
  const double l4 = std::log(4.0);
  double t[4], y[4], tm = 0, ym = 0;
  for (int s = 0; s < 4; ++s) {
    const double ld = std::log(16.0) + s * l4;
    t[s] = ld;
    y[s] = s < 3 ? -ld : -std::log(256.0) - 2.0 * (ld - std::log(256.0));
    tm += t[s] / 4;
    ym += y[s] / 4;
  }
  double sxy = 0, sxx = 0;
  for (int s = 0; s < 4; ++s) {
    sxy += (t[s] - tm) * (y[s] - ym);
    sxx += (t[s] - tm) * (t[s] - tm);
  }
  CHECK(rates[0].rate_all == Approx(-2.0 * sxy / sxx).epsilon(1e-12));
  CHECK(rates[0].rate_all == Approx(2.6).epsilon(1e-12));  // = −2·(−1.3) for these points
  CHECK(rates[0].rate_last_two == Approx(4.0).epsilon(1e-12));
}

TEST_CASE("pareto_front keeps the runs no other beats in both time and error, ties included", "[io][study]") {
  //                          0     1    2    3    4    5    6     7    8
  const std::vector<double> t{1.0, 2.0, 2.0, 2.0, 3.0, 4.0, 0.5, 5.0, 4.0};
  const std::vector<double> e{10., 5.0, 5.0, 6.0, 5.0, 1.0, 20., 2.0, 1.0};
  // 3: beaten by 1 at the same time; 4: by 1 at the same error; 7: by 5 in both.
  // 1, 2 and 5, 8 are equal pairs: neither beats the other.
  CHECK(pareto_front(t, e) == std::vector<size_t>{6, 0, 1, 2, 5, 8});
  CHECK(pareto_front({}, {}).empty());
  CHECK(pareto_front({3.0}, {1.0}) == std::vector<size_t>{0});
  CHECK_THROWS_AS(pareto_front({1.0, 2.0}, {1.0}), Error);
}

TEST_CASE("x = seconds: rates against wall time, the front over all series", "[io][study]") {
  const StudySpec spec = parse_study(json::parse(R"({"base": {"pu": {"kind": "mls"}}, "x": "seconds",
      "norms": ["h1", "l2"],
      "series": [{"label": "n=1", "set": {"pu.order": 1}},
                 {"label": "n=2", "set": {"pu.order": 2, "pu.weight.kind": "quartic_spline"}}],
      "refine": {"nodes.n": [[5, 5], [9, 9], [17, 17]]}})"), ".");
  CHECK(spec.x == StudyAxis::seconds);
  CHECK(spec_name(spec.x) == "seconds");
  std::ostringstream progress;
  // Time ∝ dofs for order 1, 4·dofs for order 2; H1 error ∝ dofs^−(order/2), so against
  // seconds the H1 rates are 0.5 and 1. One n=2 run fails: it is left out of the fit and the front.
  const StudyResult result = run_study(spec, [](const json& p) {
    json r = fake_run(p);
    const double dofs = r["dofs"].get<double>();
    const bool order2 = parse_problem(p).pu.order == 2;
    if (order2 && dofs == 289) throw NumericalError("singular");
    r["timings"]["total"] = (order2 ? 4e-3 : 1e-3) * dofs;
    return r;
  }, progress);
  const std::vector<SeriesRate> rates = fit_rates(result);
  REQUIRE(rates.size() == 4);
  CHECK(rates[0].norm == ErrorNorm::h1);
  CHECK(rates[0].rate_all == Approx(0.5).epsilon(1e-12));
  CHECK(rates[1].rate_all == Approx(1.0).epsilon(1e-12));  // L2 ∝ dofs^−1
  CHECK(rates[2].rate_all == Approx(1.0).epsilon(1e-12));
  CHECK(rates[2].points == 2);
  CHECK(rates[3].rate_all == Approx(1.5).epsilon(1e-12));

  // (seconds, H1): n=1: (0.025, 0.4), (0.081, 0.222), (0.289, 0.118); n=2: (0.1, 0.08), (0.324, 0.0247).
  // n=1 step 2 is beaten by n=2 step 0 (faster and more accurate).
  const std::vector<FrontRun> front = speed_accuracy_front(result);
  REQUIRE(front.size() == 4);
  CHECK((front[0].series == 0 && front[0].step == 0));
  CHECK((front[1].series == 0 && front[1].step == 1));
  CHECK((front[2].series == 1 && front[2].step == 0 && front[2].label == "n=2"));
  CHECK((front[3].series == 1 && front[3].step == 1));
  CHECK(front[2].seconds == Approx(0.1).epsilon(1e-12));
  CHECK(front[2].error == Approx(2.0 / 25.0).epsilon(1e-12));  // 2 · 25^−1

  const std::string dir = (std::filesystem::temp_directory_path() / "pum-test-study-seconds").string();
  std::filesystem::remove_all(dir);
  PlotOptions no_python;
  no_python.python = "/nonexistent/python3";
  no_python.script = source_dir + "/scripts/plot_study.py";
  write_study_outputs(result, dir, no_python);
  const std::string md = read_text(dir + "/rates.md");
  CHECK_THAT(md, Catch::Contains("Rates in time, error ∝ seconds^−rate"));
  CHECK_THAT(md, Catch::Contains("Speed–accuracy front (H1)"));
  const json meta = json::parse(read_text(dir + "/study.json"));
  CHECK(meta["x"] == "seconds");
  REQUIRE(meta["front"].size() == 4);
  CHECK(meta["front"][3]["step"] == 1);
  CHECK(meta["front"][3]["seconds"].get<double>() == Approx(0.324).epsilon(1e-12));
  const auto rows = read_csv(dir + "/results.csv");
  REQUIRE(rows.size() == 7);
  CHECK(rows[6][3] == "failed");
  CHECK(rows[6].size() == rows[0].size());  // the failed row is padded to the header
  std::filesystem::remove_all(dir);
}

TEST_CASE("a run that fails numerically is recorded and the study goes on", "[io][study]") {
  const StudySpec spec = parse_study(json::parse(R"({"base": {}, "x": "h",
      "refine": {"nodes.n": [[5, 5], [9, 9], [17, 17]]}})"), ".");
  std::ostringstream progress;
  const StudyResult result = run_study(spec, [](const json& p) {
    json r = fake_run(p);
    if (r["dofs"] == 81) throw NumericalError("singular moment matrix");
    r["h"] = 1.0 / (std::sqrt(r["dofs"].get<double>()) - 1.0);  // the runner's own h wins
    return r;
  }, progress);
  REQUIRE(result.runs.size() == 3);
  CHECK(result.runs[1].failed);
  CHECK_THAT(result.runs[1].failure, Catch::Contains("singular moment matrix"));
  CHECK_THAT(progress.str(), Catch::Contains("[2/3] base, step 1: FAILED: singular moment matrix"));
  CHECK(result.runs[2].h == 1.0 / 16.0);
  const std::vector<SeriesRate> rates = fit_rates(result);
  REQUIRE(rates.size() == 3);
  for (const SeriesRate& r : rates) CHECK(r.points == 2);
  // Against h = 1/(n − 1): L2 = 3 n^−2, so the fitted slope is log(25/289)/log(4/16).
  CHECK(rates[0].rate_all == Approx(std::log(25.0 / 289.0) / std::log(4.0 / 16.0)).epsilon(1e-12));

  // One step gives no rate, and says so instead of printing a number.
  const StudySpec one = parse_study(json::parse(R"({"base": {}, "norms": ["h1"]})"), ".");
  const StudyResult single = run_study(one, fake_run, progress);
  const std::vector<SeriesRate> none = fit_rates(single);
  REQUIRE(none.size() == 1);
  CHECK_FALSE(none[0].valid);
  CHECK_FALSE(none[0].valid_last_two);
  CHECK(none[0].points == 1);

  // A result without the required numbers is a programming error of the runner.
  CHECK_THROWS_AS(run_study(spec, [](const json&) { return json{{"dofs", 1}}; }, progress), Error);
}

TEST_CASE("write_study_outputs draws convergence.png and front.png", "[io][study][slow]") {
  const StudySpec spec = parse_study(json::parse(two_series_study), ".");
  std::ostringstream progress;
  const StudyResult result = run_study(spec, fake_run, progress);
  const std::string dir = (std::filesystem::temp_directory_path() / "pum-test-study-plot").string();
  std::filesystem::remove_all(dir);
  PlotOptions plot;
  plot.script = source_dir + "/scripts/plot_study.py";
  CHECK(write_study_outputs(result, dir, plot).empty());
  CHECK(std::filesystem::exists(dir + "/results.csv"));
  REQUIRE(std::filesystem::exists(dir + "/convergence.png"));
  CHECK(std::filesystem::file_size(dir + "/convergence.png") > 10000);
  std::ifstream png(dir + "/convergence.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  CHECK(std::string(magic + 1, 3) == "PNG");
  REQUIRE(std::filesystem::exists(dir + "/front.png"));
  CHECK(std::filesystem::file_size(dir + "/front.png") > 10000);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the examples in docs/problem-format.md parse", "[io][study][docs]") {
  // The ```jsonc blocks of the format description: a problem, then a study.
  const std::string doc = read_text(source_dir + "/docs/problem-format.md");
  std::vector<json> blocks;
  for (size_t at = doc.find("```jsonc\n"); at != std::string::npos; at = doc.find("```jsonc\n", at)) {
    at += 9;
    const size_t end = doc.find("```", at);
    blocks.push_back(json::parse(doc.substr(at, end - at), nullptr, true, /*ignore_comments=*/true));
    at = end + 3;
  }
  REQUIRE(blocks.size() == 2);
  const ProblemSpec problem = parse_problem(blocks[0]);
  CHECK(problem.domain.holes.size() == 1);
  CHECK(problem.boundary.size() == 2);
  const StudySpec study = parse_study(blocks[1], ".");
  CHECK(expand(study).size() == 8);
}
