// The plain model-checking queries of the shared UPPAAL corpus, with the
// answers their authors document (../shared/uppaal-corpus/README.md).

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "solver_test_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every non-control query of a TIGA demo, against the "Property is (NOT)
// satisfied." comment written above it in the .q file.
void expect_documented_answers(const std::string& name, std::size_t expected_count) {
  auto m = load_file(corpus_path("tiga/" + name + ".xml"), corpus_path("tiga/" + name + ".q"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < m->queries.size(); ++k) {
    const auto& q = m->queries[k];
    if (lang::is_control_query(q.kind)) {
      EXPECT_THROW(check(*m, k), solver::ModelError) << q.formula;
      continue;
    }
    const std::string comment = q.document ? q.document->comment.text : q.comment;
    ASSERT_NE(comment.find("satisfied"), std::string::npos)
        << name << ": no documented answer for " << q.formula;
    const bool expected = comment.find("NOT satisfied") == std::string::npos;
    const auto r = check(*m, k);
    EXPECT_EQ(verdict_letter(r), expected ? "S" : "N") << name << ": " << q.formula;
    ++checked;
  }
  EXPECT_EQ(checked, expected_count) << name;
}

// train-gate with fewer trains (the queries about the missing trains dropped).
std::unique_ptr<LoadedModel> train_gate(int trains) {
  std::string xml = read(corpus_path("ta/train-gate.xml"));
  const std::string six = "const int N = 6;";
  const auto at = xml.find(six);
  EXPECT_NE(at, std::string::npos);
  xml.replace(at, six.size(), "const int N = " + std::to_string(trains) + ";");
  auto m = std::make_unique<LoadedModel>();
  m->network =
      std::make_unique<models::Network>(importers::read_uppaal_xml(xml, "train-gate.xml", m->diagnostics));
  std::vector<models::Query> kept;
  const std::regex train(R"(Train\((\d+)\))");
  for (const auto& q : m->network->queries) {
    bool ok = true;
    for (auto it = std::sregex_iterator(q.formula.text.begin(), q.formula.text.end(), train);
         it != std::sregex_iterator(); ++it)
      ok = ok && std::stoi((*it)[1]) < trains;
    if (ok) kept.push_back(q);
  }
  m->network->queries = kept;
  return check_loaded(std::move(m));
}

}  // namespace

TEST(CorpusVerify, TrainGateAllPropertiesHold) {
  auto m = train_gate(3);
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  ASSERT_EQ(m->queries.size(), 11u);  // 5 E<>, 2 A[], 3 -->, deadlock
  EXPECT_EQ(verdicts(*m), std::string(11, 'S'));
  // DFS agrees.
  solver::CheckOptions dfs;
  dfs.order = solver::SearchOrder::depth_first;
  EXPECT_EQ(verdicts(*m, dfs), std::string(11, 'S'));
}

TEST(CorpusVerify, TrainGateFourTrainsSafetyAndLiveness) {
  auto m = train_gate(4);
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  EXPECT_EQ(verdicts(*m), std::string(m->queries.size(), 'S'));
}

TEST(CorpusVerify, TrainGateSixTrainsReachability) {
  auto m = load_file(corpus_path("ta/train-gate.xml"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  for (std::size_t k = 0; k < m->queries.size(); ++k) {
    if (m->queries[k].kind == lang::QueryKind::E_reach) {
      EXPECT_EQ(verdict_letter(check(*m, k)), "S");
    }
  }
}

TEST(CorpusVerify, FischerMutexDeadlockFreedomAndLiveness) {
  std::string xml = read(corpus_path("ta/fischer.xml"));
  const std::string six = "typedef int[1,6] id_t;";
  const auto at = xml.find(six);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, six.size(), "typedef int[1,4] id_t;");
  auto m = load_text(xml);
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  ASSERT_EQ(m->queries.size(), 3u);
  EXPECT_EQ(verdicts(*m), "SSS");
}

TEST(CorpusVerify, FischerSixMutex) {
  auto m = load_file(corpus_path("ta/fischer.xml"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  EXPECT_EQ(verdict_letter(check(*m, 0)), "S");
}

TEST(CorpusVerify, BridgeAllSafeIsReachable) {
  auto m = load_file(corpus_path("ta/bridge.xml"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  ASSERT_EQ(m->queries.size(), 7u);
  EXPECT_EQ(verdicts(*m), "SSSSSSS");
  // The witness for "all four safe" has a concrete run within the 60 minutes.
  const auto r = check(*m, 6);
  ASSERT_TRUE(r.trace);
  EXPECT_FALSE(r.trace->concrete.empty()) << "concrete run: " << static_cast<int>(r.trace->concrete_run);
  const solver::TraceState& last = r.trace->concrete.back().state;
  EXPECT_NE(m->system.describe_discrete(last.locations, last.variables).find("Viking4.safe"),
            std::string::npos);
}

TEST(CorpusVerify, SchedulingFrameworkIsRefusedForStopwatches) {
  auto m = load_file(corpus_path("ta/SchedulingFramework.xml"));
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  ASSERT_EQ(m->queries.size(), 1u);
  try {
    check(*m, 0);
    FAIL() << "verification of a stopwatch model must be refused";
  } catch (const solver::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("clock rate"), std::string::npos) << e.what();
    EXPECT_GT(e.where().line, 0);
  }
}

TEST(CorpusVerify, FireflyFalseIsUnreachable) {
  // Its query file false.q (`E<> false`) was not copied; the model's embedded query is empty.
  auto m =
      load_text(read(corpus_path("ta/firefly-sync-W2-H1-N3.xml")), {"E<> false", "E<> true", "A[] true"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  const auto r = check(*m, 0);
  EXPECT_EQ(verdict_letter(r), "N");
  EXPECT_GT(r.statistics.stored, 100u);  // the whole state space was explored
  EXPECT_EQ(verdict_letter(check(*m, 1)), "S");
  EXPECT_EQ(verdict_letter(check(*m, 2)), "S");
}

TEST(CorpusVerify, TigaDemosPlainQueries) {
  expect_documented_answers("toy11", 3);
  expect_documented_answers("toy18", 3);
  expect_documented_answers("rescue01", 2);
  expect_documented_answers("boxescontrol-cav07", 4);
  expect_documented_answers("prodcell-control-det", 3);
}

TEST(CorpusVerify, ExtrapolationVariantsAgree) {
  auto tg = train_gate(3);
  auto toy = load_file(corpus_path("tiga/toy18.xml"), corpus_path("tiga/toy18.q"));
  auto bridge = load_file(corpus_path("ta/bridge.xml"));
  for (const auto* m : {tg.get(), toy.get(), bridge.get()}) {
    ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
    for (std::size_t k = 0; k < m->queries.size(); ++k) {
      if (lang::is_control_query(m->queries[k].kind)) continue;
      const std::string reference = verdict_letter(check(*m, k));
      for (auto e : {solver::Extrapolation::max_bounds, solver::Extrapolation::lu_bounds}) {
        for (bool local : {true, false}) {
          solver::CheckOptions o;
          o.extrapolation = e;
          o.local_bounds = local;
          EXPECT_EQ(verdict_letter(check(*m, k, o)), reference)
              << m->queries[k].formula << " local " << local;
        }
      }
    }
  }
}
