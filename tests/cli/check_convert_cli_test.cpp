// `gotiga check` and `gotiga convert`: exit codes, messages, outputs.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::slurp;
using gotiga::testing::TempDir;

namespace {

std::string corpus(const std::string& rel) {
  return "'" + std::string(GOTIGA_SHARED_DIR) + "/uppaal-corpus/" + rel + "'";
}

const char* const corpus_models[] = {"ta/train-gate.xml",
                                     "ta/fischer.xml",
                                     "ta/bridge.xml",
                                     "ta/SchedulingFramework.xml",
                                     "ta/firefly-sync-W2-H1-N3.xml",
                                     "tiga/concur05.xml",
                                     "tiga/toy11.xml",
                                     "tiga/toy18.xml",
                                     "tiga/rescue01.xml",
                                     "tiga/boxescontrol-cav07.xml",
                                     "tiga/prodcell-control-det.xml",
                                     "tiga/newspaper.xml"};

const std::string small_model =
    "<nta>\n<declaration>clock x;</declaration>\n<template>\n<name>P</name>\n"
    "<location id=\"id0\"><name>A</name></location>\n<location id=\"id1\"><name>B</name></location>\n"
    "<init ref=\"id0\"/>\n<transition><source ref=\"id0\"/><target ref=\"id1\"/></transition>\n"
    "</template>\n<system>system P;</system>\n</nta>\n";

}  // namespace

TEST(CheckCommand, EveryCorpusModelChecksWithExitZero) {
  for (const char* rel : corpus_models) {
    auto r = run_gotiga("check " + corpus(rel));
    EXPECT_EQ(r.exit_code, 0) << rel << "\n" << r.err;
    EXPECT_NE(r.out.find(": ok"), std::string::npos) << rel;
    EXPECT_NE(r.out.find("processes:"), std::string::npos) << rel;
  }
}

TEST(CheckCommand, UnanalysedConstructsAreWarningsNotErrors) {
  auto news = run_gotiga("check " + corpus("tiga/newspaper.xml"));
  EXPECT_EQ(news.exit_code, 0);
  EXPECT_NE(news.err.find("warning: unanalysed construct: hybrid clock"), std::string::npos) << news.err;
  auto sched = run_gotiga("check " + corpus("ta/SchedulingFramework.xml"));
  EXPECT_EQ(sched.exit_code, 0);
  EXPECT_NE(sched.err.find("stopwatch"), std::string::npos) << sched.err;
}

TEST(CheckCommand, QueriesFromSiblingOrExplicitQueryFile) {
  auto guessed = run_gotiga("check " + corpus("tiga/concur05.xml"));
  EXPECT_NE(guessed.out.find("queries:     18"), std::string::npos) << guessed.out;
  auto explicit_q = run_gotiga("check " + corpus("ta/fischer.xml") + " " + corpus("tiga/toy11.q"));
  EXPECT_EQ(explicit_q.exit_code, 2);  // toy11's queries name Foo, unknown in fischer
  auto same = run_gotiga("check " + corpus("tiga/toy11.xml") + " " + corpus("tiga/toy11.q"));
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("queries:     5"), std::string::npos) << same.out;
}

// The whole table, as printed for a model without errors: template counts
// beside the instantiated system's.
TEST(CheckCommand, TextSummary) {
  auto r = run_gotiga("check " + corpus("tiga/concur05.xml"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_NE(r.out.find("concur05.xml: ok\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(r.out.find(": ok\n")),
            ": ok\n"
            "  templates:   1\n"
            "  processes:   1\n"
            "  clocks:      1\n"
            "  variables:   0 (state vector slots)\n"
            "  channels:    0\n"
            "  locations:   6 in templates, 6 in processes\n"
            "  edges:       7 in templates (3 uncontrollable), 7 in processes\n"
            "  queries:     18\n"
            "  unanalysed:  0 construct(s)\n"
            "  warnings:    0\n");
}

TEST(CheckCommand, JsonSummary) {
  auto r = run_gotiga("check --json " + corpus("tiga/concur05.xml"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\"ok\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"uncontrollable_edges\": 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"clocks\": 1"), std::string::npos) << r.out;
  TempDir dir;
  auto bad = run_gotiga("check --json " + dir.write("bad.xml", "<nta><template>"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("\"ok\": false"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("\"severity\": \"error\""), std::string::npos) << bad.out;
  // The system's counts only once its meaning was checked.
  EXPECT_EQ(bad.out.find("\"processes\""), std::string::npos) << bad.out;
  EXPECT_NE(r.out.find("\"processes\": 1,\n  \"clocks\": 1"), std::string::npos) << r.out;
}

TEST(CheckCommand, BadInputExitsTwoWithFileLineColumnAndPath) {
  TempDir dir;
  std::string dangling = small_model;
  dangling.replace(dangling.find("<target ref=\"id1\"/>"), 19, "<target ref=\"id7\"/>");
  auto r = run_gotiga("check " + dir.write("dangling.xml", dangling));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("dangling.xml:8:32: error: <target ref=\"id7\"> does not name a location"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(in /nta/template[1]/transition[1]/target)"), std::string::npos) << r.err;

  auto malformed =
      run_gotiga("check " + dir.write("malformed.xml", "<nta>\n<system>system P;</sys>\n</nta>"));
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.err.find("malformed.xml:2:"), std::string::npos) << malformed.err;
  EXPECT_NE(malformed.err.find("malformed XML"), std::string::npos) << malformed.err;

  std::string unknown_id = small_model;
  unknown_id.replace(unknown_id.find("<target ref=\"id1\"/>"), 19,
                     "<target ref=\"id1\"/><label kind=\"guard\">y &gt; 1</label>");
  auto sem = run_gotiga("check " + dir.write("unknown.xml", unknown_id));
  EXPECT_EQ(sem.exit_code, 2);
  EXPECT_NE(sem.err.find("unknown.xml:8:"), std::string::npos) << sem.err;
  EXPECT_NE(sem.err.find("label[guard]"), std::string::npos) << sem.err;

  auto missing = run_gotiga("check " + dir.file("no-such-file.xml"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot open file"), std::string::npos) << missing.err;
}

TEST(CheckCommand, HelpAndUsageErrors) {
  auto help = run_gotiga("check --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
  EXPECT_EQ(run_gotiga("check").exit_code, 2);
}

TEST(ConvertCommand, XmlProfilesAndDot) {
  TempDir dir;
  auto r5 = run_gotiga("convert " + corpus("tiga/concur05.xml") + " " + dir.file("c5.xml"));
  EXPECT_EQ(r5.exit_code, 0) << r5.err;
  EXPECT_NE(slurp(dir.file("c5.xml")).find("flat-1_6.dtd"), std::string::npos);
  EXPECT_EQ(run_gotiga("check " + dir.file("c5.xml")).exit_code, 0);

  auto r4 = run_gotiga("convert " + corpus("ta/firefly-sync-W2-H1-N3.xml") + " " + dir.file("f4.xml") +
                       " --profile uppaal4");
  EXPECT_EQ(r4.exit_code, 0) << r4.err;
  EXPECT_NE(slurp(dir.file("f4.xml")).find("flat-1_2.dtd"), std::string::npos);
  EXPECT_EQ(slurp(dir.file("f4.xml")).find("<transition id="), std::string::npos);

  auto t = run_gotiga("convert " + corpus("tiga/toy11.xml") + " " + dir.file("t.xml") + " -p tiga017");
  EXPECT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(slurp(dir.file("t.q")).find("control: A<> Foo.Good"), std::string::npos);

  auto d = run_gotiga("convert " + corpus("tiga/concur05.xml") + " " + dir.file("c.dot"));
  EXPECT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(slurp(dir.file("c.dot")).rfind("digraph", 0), 0u);
  auto only =
      run_gotiga("convert " + corpus("tiga/rescue01.xml") + " " + dir.file("r.dot") + " --template Hero");
  EXPECT_EQ(only.exit_code, 0) << only.err;
  EXPECT_EQ(slurp(dir.file("r.dot")).find("Plane"), std::string::npos);
}

TEST(ConvertCommand, BadArgumentsExitTwo) {
  TempDir dir;
  auto ext = run_gotiga("convert " + corpus("tiga/toy11.xml") + " " + dir.file("out.txt"));
  EXPECT_EQ(ext.exit_code, 2);
  EXPECT_NE(ext.err.find("cannot tell the output format"), std::string::npos) << ext.err;
  auto prof =
      run_gotiga("convert " + corpus("tiga/toy11.xml") + " " + dir.file("o.xml") + " --profile uppaal3");
  EXPECT_EQ(prof.exit_code, 2);
  EXPECT_NE(prof.err.find("unknown export profile 'uppaal3'"), std::string::npos) << prof.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.xml")));
  auto tpl = run_gotiga("convert " + corpus("tiga/toy11.xml") + " " + dir.file("o.dot") + " --template Nope");
  EXPECT_EQ(tpl.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.dot")));
  EXPECT_EQ(run_gotiga("convert --help").exit_code, 0);
}

TEST(ConvertCommand, FailedConversionNeverLeavesAPartialFile) {
  TempDir dir;
  // Bad input: the existing output stays as it was, and no temporary file is left behind.
  const std::string out = dir.write("out.xml", "old content");
  auto bad = run_gotiga("convert " + dir.write("bad.xml", "<nta><template>") + " " + out);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(slurp(out), "old content");
  // Unwritable destination: exit 2, nothing created.
  auto nowhere = run_gotiga("convert " + corpus("tiga/toy11.xml") + " " + dir.file("missing/dir/o.xml"));
  EXPECT_EQ(nowhere.exit_code, 2);
  EXPECT_NE(nowhere.err.find("cannot write output file"), std::string::npos) << nowhere.err;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.file(""))) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 2u);  // out.xml and bad.xml only
}

TEST(CheckCommand, UnknownElementsAreNotesShownOnlyWithVerbose) {
  TempDir dir;
  std::string model = small_model;
  model.replace(model.find("</template>"), 11, "<gizmo size=\"3\"/></template>");
  const std::string path = dir.write("gizmo.xml", model);
  auto quiet = run_gotiga("check " + path);
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("gizmo"), std::string::npos) << quiet.err;
  auto verbose = run_gotiga("check -v " + path);
  EXPECT_EQ(verbose.exit_code, 0);
  EXPECT_NE(verbose.err.find("note: unknown element <gizmo> kept for round trip"), std::string::npos)
      << verbose.err;
  // ... and it survives conversion.
  EXPECT_EQ(run_gotiga("convert " + path + " " + dir.file("out.xml")).exit_code, 0);
  EXPECT_NE(slurp(dir.file("out.xml")).find("<gizmo size=\"3\"/>"), std::string::npos);
}

TEST(ConvertCommand, LineCommentsAboveAQueryBecomeItsComment) {
  TempDir dir;
  const std::string model = dir.write("m.xml", small_model);
  const std::string queries = dir.write("m.q",
                                        "//This file was generated from UPPAAL 4.0.0\n\n"
                                        "// B is reachable\n// (P moves once)\nE<> P.B\n\n"
                                        "/*\nblock\n*/\n// and a line\nA[] true\n\n"
                                        "// dropped: a blank line follows\n\nE<> P.A\n");
  auto r = run_gotiga("convert " + model + " " + dir.file("out.xml") + " -p tiga017 --queries " + queries);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string q = slurp(dir.file("out.q"));
  EXPECT_NE(q.find("/*\nB is reachable\n(P moves once)\n*/\nE<> P.B\n"), std::string::npos) << q;
  EXPECT_NE(q.find("/*\nblock\nand a line\n*/\nA[] true\n"), std::string::npos) << q;
  EXPECT_NE(q.find("/*\n\n*/\nE<> P.A\n"), std::string::npos) << q;
  EXPECT_EQ(q.find("dropped"), std::string::npos) << q;
  EXPECT_EQ(q.find("generated from UPPAAL"), std::string::npos) << q;
  auto x = run_gotiga("convert " + model + " " + dir.file("out5.xml") + " --queries " + queries);
  ASSERT_EQ(x.exit_code, 0) << x.err;
  EXPECT_NE(slurp(dir.file("out5.xml")).find("B is reachable"), std::string::npos);
}

TEST(CheckCommand, MisspeltAttributesAndElementsThatChangeMeaningAreWarnedAbout) {
  TempDir dir;
  std::string model = small_model;
  // controlable="false": the edge would silently stay the controller's.
  model.replace(model.find("<transition>"), 12, "<transition controlable=\"false\">");
  model.replace(model.find("</template>"), 11,
                "<transiton><source ref=\"id1\"/><target ref=\"id0\"/></transiton></template>");
  const std::string path = dir.write("typo.xml", model);
  auto r = run_gotiga("check " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: unknown attribute controlable=\"false\" on <transition>: did you mean "
                       "controllable?"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("warning: unknown element <transiton> in <template>: did you mean <transition>?"),
            std::string::npos)
      << r.err;
  // Unknown names that are no near miss stay quiet notes.
  std::string other = small_model;
  other.replace(other.find("<transition>"), 12, "<transition tag=\"a\">");
  auto quiet = run_gotiga("check " + dir.write("other.xml", other));
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err.find("warning"), std::string::npos) << quiet.err;
}
